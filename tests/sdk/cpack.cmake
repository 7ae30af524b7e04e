# cmake -DHYDRA_BINARY_DIR=... -DSCRATCH=... -DCPACK=... -P cpack.cmake
#
# cpack (CPACK_GENERATOR DEB, cmake/HydraInstall.cmake) of the build into
# SCRATCH (its staging install too: nothing is installed on the system),
# then the package's file list (dpkg-deb -c) must hold the executable, the
# core library, the SDK headers, a plugin and the CMake package.
cmake_minimum_required(VERSION 3.22)
foreach(v HYDRA_BINARY_DIR SCRATCH CPACK)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "cpack.cmake: -D${v}=... is required")
  endif()
endforeach()
find_program(DPKG_DEB dpkg-deb REQUIRED)
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
execute_process(COMMAND ${CPACK} --config ${HYDRA_BINARY_DIR}/CPackConfig.cmake -G DEB -B ${SCRATCH}
                WORKING_DIRECTORY ${SCRATCH} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(GLOB debs ${SCRATCH}/*.deb)
list(LENGTH debs n)
if(NOT rc EQUAL 0 OR NOT n EQUAL 1)
  message(FATAL_ERROR "cpack test: cpack failed (${rc}) or made ${n} packages:\n${out}")
endif()
execute_process(COMMAND ${DPKG_DEB} -c ${debs} RESULT_VARIABLE rc OUTPUT_VARIABLE files ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cpack test: dpkg-deb -c ${debs} failed: ${err}")
endif()
foreach(expected
    "usr/bin/hydra\n"
    "usr/share/hydra/defaults\\.yaml\n"
    "usr/lib/libhydra_core\\.so\\.0\\.1\\.0\n"
    "usr/lib/libhydra_core\\.so\\.0\\.1 -> libhydra_core\\.so\\.0\\.1\\.0\n"
    "usr/include/hydra/plugin/plugin\\.hpp\n"
    "usr/include/hydra/testing/first_order\\.hpp\n"
    "usr/lib/hydra/plugins/libhydra_plugin_deep_water\\.so\n"
    "usr/lib/cmake/Hydra/HydraConfig\\.cmake\n"
    "usr/lib/cmake/Hydra/HydraConfigVersion\\.cmake\n"
    "usr/lib/cmake/Hydra/HydraPlugin\\.cmake\n")
  if(NOT files MATCHES "\\./${expected}")
    message(FATAL_ERROR "cpack test: ${debs} has no file matching ${expected}; it holds:\n${files}")
  endif()
endforeach()
if(files MATCHES "test_plugins|libhydra_plugin_(testabi|fixture|faulty|duplicate_csv)")
  message(FATAL_ERROR "cpack test: ${debs} holds a test-only plugin:\n${files}")
endif()
execute_process(COMMAND ${DPKG_DEB} -f ${debs} Package Depends Maintainer OUTPUT_VARIABLE fields)
message(STATUS "cpack test: ${debs}\n${fields}")
# Debian policy 5.6.2: "Name <email>", the builder's (DEBFULLNAME, DEBEMAIL or user@host).
if(NOT fields MATCHES "Maintainer: [^\n<]+ <[^ @>\n]+@[^ >\n]+>")
  message(FATAL_ERROR "cpack test: ${debs} has no Maintainer of the form Name <email>:\n${fields}")
endif()
