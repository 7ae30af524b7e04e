# HydRA consumed as a package, as fmt's test/find-package-test and deal.II's
# examples are: the current build installed into a scratch prefix, and
# examples/plugin-template built against it out of tree (find_package.cmake);
# the Debian package of the install tree (cpack.cmake). Both read the build
# tree (every installed target built: the default build, scripts/test) and
# write only under their scratch folder, outside the source tree, one per
# build tree. Not in the sanitizer builds: the consumer is configured with
# CMAKE_PREFIX_PATH only, so it is built without their runtimes.
if(HYDRA_SANITIZE OR HYDRA_TSAN OR HYDRA_FUZZ)
  return()
endif()
string(MD5 build_id "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${build_id}" 0 12 build_id)
set(scratch "$ENV{TMPDIR}")
if(NOT scratch)
  set(scratch /tmp)
endif()
set(scratch "${scratch}/hydra-sdk-${build_id}")

add_test(NAME Sdk.FindPackageBuildsThePluginTemplate
  COMMAND ${CMAKE_COMMAND}
    -DHYDRA_BINARY_DIR=${CMAKE_BINARY_DIR} -DHYDRA_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DSCRATCH=${scratch}/find_package -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package.cmake)
# COST: started first by ctest -j (it compiles the template: ~30 s cold).
set_tests_properties(Sdk.FindPackageBuildsThePluginTemplate PROPERTIES LABELS "unit;sdk" TIMEOUT 600 COST 30)

add_test(NAME Sdk.DebianPackageHoldsTheInstallTree
  COMMAND ${CMAKE_COMMAND} -DHYDRA_BINARY_DIR=${CMAKE_BINARY_DIR} -DSCRATCH=${scratch}/cpack -DCPACK=${CMAKE_CPACK_COMMAND}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cpack.cmake)
set_tests_properties(Sdk.DebianPackageHoldsTheInstallTree PROPERTIES LABELS "unit;sdk" TIMEOUT 300 COST 5)
