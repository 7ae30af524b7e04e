# cmake -DHYDRA_BINARY_DIR=... -DHYDRA_SOURCE_DIR=... -DSCRATCH=... -DBUILD_TYPE=...
#       [-DLAUNCHER=ccache] -P find_package.cmake
#
# What a newcomer does (docs/plugins.md, "Out-of-tree plugins"):
#  1. cmake --install the build into SCRATCH/prefix;
#  2. copy examples/plugin-template to SCRATCH/plugin-template (outside the
#     source tree), configure it with -DCMAKE_PREFIX_PATH=SCRATCH/prefix only
#     (and the generator and build type), build it, run its ctest;
#  3. SCRATCH/prefix/bin/hydra plugins --plugin-path <its build dir> lists
#     double_body;
#  4. SCRATCH/prefix/bin/hydra run hemisphere_double_body.yaml (the config
#     finds the plugin through plugins.paths) writes added_mass.csv with the
#     surge added mass rho pi a^3 / 3 of the template's test.
# LAUNCHER (the build's compiler launcher, ccache) reaches the consumer
# through the environment (CMAKE_CXX_COMPILER_LAUNCHER), not its command line.
cmake_minimum_required(VERSION 3.22)
foreach(v HYDRA_BINARY_DIR HYDRA_SOURCE_DIR SCRATCH BUILD_TYPE)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "find_package.cmake: -D${v}=... is required")
  endif()
endforeach()
string(TIMESTAMP start "%s")

# Runs a command; fails the test with its output if it fails. OUTPUT_VARIABLE out.
function(step what)
  cmake_parse_arguments(S "" "WORKING_DIRECTORY" "COMMAND" ${ARGN})
  if(NOT S_WORKING_DIRECTORY)
    set(S_WORKING_DIRECTORY ${SCRATCH})
  endif()
  execute_process(COMMAND ${S_COMMAND} WORKING_DIRECTORY ${S_WORKING_DIRECTORY}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sdk test: ${what} failed (${rc}):\n  ${S_COMMAND}\n${out}")
  endif()
  message(STATUS "sdk test: ${what}: ok")
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${SCRATCH}/prefix)
set(project ${SCRATCH}/plugin-template)
set(build ${project}/build)
file(REMOVE_RECURSE ${SCRATCH})  # every run from nothing
file(MAKE_DIRECTORY ${SCRATCH})
unset(ENV{HYDRA_PLUGIN_PATH})
if(LAUNCHER)
  set(ENV{CMAKE_CXX_COMPILER_LAUNCHER} "${LAUNCHER}")
endif()

step("cmake --install into ${prefix}" COMMAND ${CMAKE_COMMAND} --install ${HYDRA_BINARY_DIR} --prefix ${prefix})
file(COPY ${HYDRA_SOURCE_DIR}/examples/plugin-template/ DESTINATION ${project}
     PATTERN build EXCLUDE PATTERN out EXCLUDE)
step("configure the plugin template against the prefix"
     COMMAND ${CMAKE_COMMAND} -S ${project} -B ${build} -G Ninja -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
             -DCMAKE_PREFIX_PATH=${prefix})
step("build it" COMMAND ${CMAKE_COMMAND} --build ${build})
step("its tests" COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)
if(NOT out MATCHES "100% tests passed")
  message(FATAL_ERROR "sdk test: the template's ctest passed no test:\n${out}")
endif()

step("hydra plugins --plugin-path" COMMAND ${prefix}/bin/hydra plugins --plugin-path ${build})
if(NOT out MATCHES "\ngreen +double_body +green function +double_body +1\\.0\\.0")
  message(FATAL_ERROR "sdk test: `hydra plugins --plugin-path ${build}` does not list double_body:\n${out}")
endif()
if(NOT out MATCHES "\ngreen +deep_water ")
  message(FATAL_ERROR "sdk test: the installed hydra does not find its own plugins (lib/hydra/plugins):\n${out}")
endif()

step("hydra run hemisphere_double_body.yaml" COMMAND ${prefix}/bin/hydra -q run hemisphere_double_body.yaml
     WORKING_DIRECTORY ${project})
set(table ${project}/out/hemisphere_double_body/added_mass.csv)
if(NOT EXISTS ${table})
  message(FATAL_ERROR "sdk test: hydra run wrote no ${table}")
endif()
file(STRINGS ${table} rows REGEX "^double_body,0,hemi,surge,hemi,surge,")
list(LENGTH rows n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "sdk test: ${table} has ${n} surge-surge rows of double_body at omega 0")
endif()
string(REGEX REPLACE ".*," "" a11 "${rows}")
# rho pi a^3 / 3 = 1047.198 kg (a = 1 m, rho = 1000); 1024 panels: -0.17%
# (the template's test), here within 0.4%.
if(NOT (a11 GREATER 1043.0 AND a11 LESS 1051.4))
  message(FATAL_ERROR "sdk test: surge added mass ${a11} kg, not rho pi a^3 / 3 = 1047.2 kg within 0.4%")
endif()
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "sdk test: A11 = ${a11} kg; ${seconds} s")
