# telecosim_warnings(<target>): the warning policy for our own code.
function(telecosim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
                         # designated initialisers rely on member defaults (GCC 12 warns)
                         -Wno-missing-field-initializers)
endfunction()
