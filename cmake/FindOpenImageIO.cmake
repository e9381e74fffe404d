# Finds OpenImageIO through its pkg-config file and provides OpenImageIO::OpenImageIO.
#
# Debian 12's OpenImageIOConfig.cmake fails unless the command-line tools (openimageio-tools,
# which pulls in Qt) are installed, because it checks every exported executable; the library
# itself only needs libopenimageio-dev.
find_package(PkgConfig REQUIRED QUIET)
pkg_check_modules(OpenImageIO QUIET IMPORTED_TARGET OpenImageIO)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenImageIO
    REQUIRED_VARS OpenImageIO_LINK_LIBRARIES
    VERSION_VAR OpenImageIO_VERSION)
if(OpenImageIO_FOUND AND NOT TARGET OpenImageIO::OpenImageIO)
    add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OpenImageIO)
endif()
