# The kernel: motions, exact SDOF response, spectra, SI, PV, filters, loading, assessment.
# Sources are globbed so that each component can add its files without editing this list.
file(GLOB_RECURSE RUNSAFE_KERNEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")

add_library(runsafe_kernel STATIC ${RUNSAFE_KERNEL_SOURCES})
add_library(runsafe::kernel ALIAS runsafe_kernel)
set_target_properties(runsafe_kernel PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME kernel
                                                OUTPUT_NAME runsafe)
target_include_directories(runsafe_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# runsafe_warnings only in the build interface: it is not exported, and the installed static
# kernel must not name it (package.installed_paths checks the export file).
target_link_libraries(runsafe_kernel
  PRIVATE $<BUILD_INTERFACE:runsafe_warnings> Eigen3::Eigen yaml-cpp PkgConfig::RUNSAFE_LIBYAML OpenSSL::Crypto
          nlohmann_json::nlohmann_json fmt::fmt Boost::headers ${CMAKE_DL_LIBS})
target_compile_definitions(runsafe_kernel PRIVATE BOOST_DLL_USE_STD_FS)
# Reproducible floating point: the compiler never fuses a*b+c on its own (it would do so in some
# instruction-set paths and not in others); fused multiply-adds are written out where wanted.
target_compile_options(runsafe_kernel PRIVATE -ffp-contract=off)

# The install layout, compiled into the one source of the data-location policy (runsafe/paths.hpp);
# nothing of the build or source tree is compiled in.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "RUNSAFE_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";RUNSAFE_INSTALL_BINDIR=\"${CMAKE_INSTALL_BINDIR}\";RUNSAFE_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";RUNSAFE_INSTALL_DATADIR=\"${CMAKE_INSTALL_DATADIR}\"")

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/runsafe/version.hpp @ONLY)
