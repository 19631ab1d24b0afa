// runsafe.h in a C++17 translation unit (with the docs example, built as C++17 from a copy): the
// C API is how code that is not C++20 embeds runsafe. Nothing C++ crosses the header.
#include <runsafe.h>
#include <runsafe.h>  // include guard

#include <type_traits>

static_assert(__cplusplus == 201703L, "this translation unit is meant to be C++17");
static_assert(std::is_standard_layout_v<runsafe_engine_options> && std::is_trivial_v<runsafe_engine_options>,
              "the options struct is plain C data");
static_assert(RUNSAFE_OK == 0 && RUNSAFE_VERDICT_FAIL == 1 && RUNSAFE_C_API_VERSION == 1, "C API values");
static_assert(std::is_same_v<decltype(&runsafe_assess_class),
                             runsafe_status (*)(runsafe_engine*, const char*, const char*, const char*, double,
                                                runsafe_result**)>,
              "extern \"C\" function types");
