# CPack post-build script (CPACK_POST_BUILD_SCRIPTS, top-level CMakeLists.txt): the Debian package
# leaves the linker cache to dpkg's `ldconfig` trigger instead of maintainer scripts.
#
# CPackDeb writes a `postinst` and a `postrm` that run `ldconfig` whenever the package holds a
# shared library in /usr/lib (here librunsafe_c.so.1), and offers no switch to leave them out.
# Debian policy 8.1.1 asks shared-library packages for the trigger `activate-noawait ldconfig`
# instead (libc-bin runs ldconfig once, after all packages of a run are unpacked); the `triggers`
# control file comes with the package through CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA. Without any
# maintainer script, dpkg can also install the package into a scratch root as any user
# (tests/package/dpkg.sh), which a script run chrooted (root only) or chrootless (the machine's
# own linker cache) ruled out.
#
# So each .deb made is unpacked with `dpkg-deb --raw-extract`, the two generated scripts are
# removed (only when they are exactly CPack's ldconfig calls: any other script is an error, never
# dropped silently), and the package is built again with `dpkg-deb --build --root-owner-group`
# (owner root:root as CPack's; gzip -6, which gives the size CPack's own gzip gave). CPack's archive
# is left uncompressed for it (CPACK_DEBIAN_COMPRESSION_TYPE none), so the data are compressed
# once. The data, md5sums and control fields are unchanged.
foreach(deb IN LISTS CPACK_PACKAGE_FILES)
  if(NOT deb MATCHES "[.]deb$")
    continue()
  endif()
  find_program(DPKG_DEB dpkg-deb REQUIRED)
  set(dir "${deb}.unpacked")
  file(REMOVE_RECURSE "${dir}")
  # umask 022: as any user, tar would otherwise apply the caller's umask to the unpacked modes.
  execute_process(COMMAND sh -c "umask 022 && exec \"$0\" --raw-extract \"$1\" \"$2\"" "${DPKG_DEB}" "${deb}" "${dir}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --raw-extract ${deb}: ${err}")
  endif()
  if(NOT EXISTS "${dir}/DEBIAN/triggers")
    message(FATAL_ERROR "${deb}: no triggers control file (CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA)")
  endif()
  foreach(script IN ITEMS postinst postrm)
    if(NOT EXISTS "${dir}/DEBIAN/${script}")
      continue()
    endif()
    file(READ "${dir}/DEBIAN/${script}" text)
    # CPackDeb's text (Internal/CPack/CPackDeb and cmCPackDebGenerator): set -e, ldconfig on
    # configure (postinst) or remove (postrm), and nothing else.
    string(REGEX REPLACE "[ \t\n]+" " " flat "${text}")
    if(NOT flat MATCHES "^#!/bin/sh set -e if \\[ \"\\$1\" = \"(configure|remove)\" \\]; then ldconfig fi ?$")
      message(FATAL_ERROR "${deb}: its ${script} is not CPack's ldconfig call alone; not removing it:\n${text}")
    endif()
    file(REMOVE "${dir}/DEBIAN/${script}")
  endforeach()
  execute_process(COMMAND "${DPKG_DEB}" --root-owner-group -Zgzip -z6 --build "${dir}" "${deb}.new"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpkg-deb --build ${dir}: ${out}${err}")
  endif()
  file(RENAME "${deb}.new" "${deb}")
  file(REMOVE_RECURSE "${dir}")
endforeach()
