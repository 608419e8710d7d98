# Every third-party library seatsim uses, found once here. docs/architecture.md says why each is there.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)          # Eigen3::Eigen
find_package(yaml-cpp REQUIRED)                      # yaml-cpp (target name of Debian's 0.7 package)
find_package(nlohmann_json 3.10 REQUIRED)            # nlohmann_json::nlohmann_json
find_package(CLI11 REQUIRED)                         # CLI11::CLI11
find_package(PNG REQUIRED)                           # PNG::PNG
find_package(assimp 5.2 REQUIRED)                    # assimp::assimp (asking for 5.2.5 fails: its config says 5.2.4)
find_package(ZLIB REQUIRED)                          # assimp needs it and does not pull it in
find_package(TinyGLTF 2.7 REQUIRED)                  # TinyGLTF::TinyGLTF, writes animation.glb (and reads it in the tests)
find_package(OpenSSL REQUIRED)                       # OpenSSL::Crypto, SHA-256 of the deck for the manifest
find_package(mstch REQUIRED)                         # mstch::mstch, mustache templates for the HTML report
# libcsv (libcsv-dev) ships no CMake or pkg-config file: found by header and library.
find_path(LIBCSV_INCLUDE_DIR csv.h REQUIRED)
find_library(LIBCSV_LIBRARY csv REQUIRED)
add_library(libcsv::libcsv UNKNOWN IMPORTED)        # libcsv::libcsv, splits the cells of CSV test files
set_target_properties(libcsv::libcsv PROPERTIES IMPORTED_LOCATION "${LIBCSV_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${LIBCSV_INCLUDE_DIR}")
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-png cairo-svg)   # PkgConfig::CAIRO
if(SEATSIM_WITH_OSMESA)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)     # PkgConfig::OSMESA; optional: without it frames are skipped
endif()
if(SEATSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SEATSIM_BUILD_BENCH)
  find_package(benchmark QUIET)
endif()
