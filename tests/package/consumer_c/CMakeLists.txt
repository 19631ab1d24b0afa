# A C project that embeds runsafe from an installed tree through the C API (docs/embedding.md):
# only a C compiler, and only the `c` component, so none of the kernel's C++ development
# packages is looked for. It builds the docs example, docs/examples/embed.c (RUNSAFE_C_EXAMPLE).
cmake_minimum_required(VERSION 3.25)
project(runsafe_consumer_c LANGUAGES C)
find_package(runsafe 0.1 REQUIRED COMPONENTS c)
if(TARGET runsafe::kernel)
  message(FATAL_ERROR "find_package(runsafe COMPONENTS c) loaded the C++ kernel targets too")
endif()
add_executable(runsafe_consumer_c ${RUNSAFE_C_EXAMPLE})
set_target_properties(runsafe_consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(runsafe_consumer_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(runsafe_consumer_c PRIVATE runsafe::c)
