export PKG_CONFIG_PATH="$PREFIX/lib/pkgconfig"  # where hvg was installed
${CXX:-c++} -std=c++17 -O2 main.cpp -o app $(pkg-config --cflags --libs hvg)
