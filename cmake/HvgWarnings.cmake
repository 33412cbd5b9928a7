# hvg_warnings(target): the project's own code builds with -Wall -Wextra and no warning.
function(hvg_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${HVG_WERROR}>:-Werror>)
endfunction()
option(HVG_WERROR "Treat warnings in the project's own code as errors" OFF)
