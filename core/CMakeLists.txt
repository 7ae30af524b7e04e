# hydra_core: the runtime, mesh, hydrostatics, config and plugin interfaces.
# Shared, so that the executable and every plugin see one copy of its types.
add_library(hydra_core SHARED
  src/error.cpp
  src/suggest.cpp
  src/log.cpp
  src/descriptor.cpp
  src/params.cpp
  src/plugin.cpp
  src/registry.cpp
  src/mesh.cpp
  src/rankine.cpp
  src/checks.cpp
  src/hydrostatics.cpp
  src/results.cpp
  src/config.cpp
  src/pipeline.cpp
  src/waves.cpp
  src/solver.cpp
  src/first_order.cpp
  src/motions.cpp
)
add_library(hydra::core ALIAS hydra_core)
target_link_options(hydra_core PRIVATE -Wl,--no-undefined)
target_include_directories(hydra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(hydra_core PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(hydra_core
  PUBLIC Eigen3::Eigen Boost::headers fmt::fmt
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp spdlog::spdlog LAPACK::LAPACK BLAS::BLAS ${CMAKE_DL_LIBS})

add_executable(hydra app/main.cpp)
target_link_libraries(hydra PRIVATE hydra::core CLI11::CLI11 spdlog::spdlog yaml-cpp)
