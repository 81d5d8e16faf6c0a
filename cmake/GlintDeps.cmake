# Every dependency comes from a Debian 12 package (scripts/install-deps.sh). Each library links
# what it uses PRIVATE, and PUBLIC only what its own headers include, so the glint binary loads
# only the shared libraries it calls (start-up time: bench/bench_startup.sh).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)        # dynamics headers (PUBLIC)
find_package(Boost 1.74 REQUIRED)                  # odeint, elliptic integrals (dynamics, PRIVATE)
find_package(TBB REQUIRED)                         # parallel loops (dynamics, renderer, server)
find_package(nlohmann_json 3 REQUIRED)             # JSON (dynamics headers, PUBLIC)
find_package(CLI11 REQUIRED)                       # command line (server/cli headers, PUBLIC)
find_package(embree 3 REQUIRED)                    # ray tracing (renderer/scene/embree.hpp, PUBLIC)
find_package(assimp 5.2 REQUIRED)                  # mesh import (renderer, PRIVATE)
find_package(OpenEXR 3 REQUIRED CONFIG)            # EXR images (renderer/film, PRIVATE)
find_package(PNG REQUIRED)                         # PNG images (renderer/film, PRIVATE)
find_package(ZLIB REQUIRED)                        # PNG compression settings (renderer/film, PRIVATE)
# Drawing and colour maps only: OpenCV's imgcodecs pulls ~120 shared libraries (GDAL, GDCM,
# poppler, HDF5 ...) into every start-up, so images are written through OpenEXR and libpng.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)  # time scales, frames (dynamics, PRIVATE)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)    # FFT power spectra (server/analysis, PRIVATE)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # headless OpenGL, raster engine (renderer/raster, PRIVATE)

find_package(cpprestsdk REQUIRED)                  # HTTP listener (server/http, glint_service PRIVATE)
find_package(OpenSSL REQUIRED)                     # needed by Debian's cpprestsdk at link time (glint_service PRIVATE)
find_package(SQLite3 REQUIRED)                     # job store (server/service, glint_service PRIVATE)
# The Debian packages stay in scripts/install-deps.sh.

if(GLINT_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
