# libnetcdf (Debian libnetcdf-dev, scripts/setup), found through its pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
hydra_add_plugin(io netcdf SOURCES netcdf.cpp LIBRARIES PkgConfig::NETCDF TESTS test_netcdf.cpp)
