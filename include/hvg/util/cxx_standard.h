// hvg's headers need C++17 or later; a consumer compiled as an older standard stops here with a
// message instead of errors deep in the headers. Neither the CMake package nor hvg.pc sets the
// standard (a C++20 program keeps C++20); see docs/install.md.
#pragma once

#if defined(_MSVC_LANG) && _MSVC_LANG > __cplusplus
#define HVG_CXX_STANDARD_SEEN _MSVC_LANG
#else
#define HVG_CXX_STANDARD_SEEN __cplusplus
#endif
#if HVG_CXX_STANDARD_SEEN < 201703L
#error "hvg needs C++17 or later: compile with -std=c++17 (or a later standard)"
#endif
#undef HVG_CXX_STANDARD_SEEN
