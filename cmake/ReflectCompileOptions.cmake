# Compile options of the project's own targets, set per target so that a
# project building or consuming the engine keeps its own flags. Warnings as
# errors: -DCMAKE_COMPILE_WARNING_AS_ERROR=ON (what CI does).
#
# -Wmissing-field-initializers fires on every `VkFoo info{sType}`; GCC 12's
# -Wrestrict reports std::string concatenation falsely (GCC bug 105329).
# Error messages (__FILE__) and debug information name source files
# relative to the project, so that no path of the machine that built them is
# in the binaries (what Debian's dpkg-buildflags does too; a debugger run
# elsewhere is pointed at the sources with `directory`).
function(reflect_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> -ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
endfunction()
