# `cmake --install` and `cpack -G DEB`: the program, the data it reads at run time (found relative
# to the executable: src/io/data_dir.hpp), a desktop entry, its icon and a man page made from the
# program's own --help (and README's table of exit codes) at build time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(SLERPVIZ_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/slerpviz)

add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/slerpviz.1.gz
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/cmake/make_manpage.py $<TARGET_FILE:slerpviz>
          ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_BINARY_DIR}/slerpviz.1.gz
  DEPENDS slerpviz ${PROJECT_SOURCE_DIR}/cmake/make_manpage.py ${PROJECT_SOURCE_DIR}/README.md
  COMMENT "man page: slerpviz.1.gz from slerpviz --help"
  VERBATIM)
add_custom_target(slerpviz_manpage ALL DEPENDS ${PROJECT_BINARY_DIR}/slerpviz.1.gz)

install(TARGETS slerpviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/slerpviz.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The licence is in copyright (below), as Debian asks: not a second time as LICENSE.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Debian's own files of a package: copyright (machine-readable) and changelog.gz (gzip -n: no name
# or date in it, as make_manpage.py does the man page, so two builds give the same bytes).
# cmake/debian/changelog's newest entry is the one truth for the maintainer, and must name the
# project's version.
set(_deb_dir ${PROJECT_SOURCE_DIR}/cmake/debian)
file(STRINGS ${_deb_dir}/changelog _deb_first LIMIT_COUNT 1)
if(NOT _deb_first MATCHES "^slerpviz \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "cmake/debian/changelog: its first entry is not version ${PROJECT_VERSION}: ${_deb_first}")
endif()
file(STRINGS ${_deb_dir}/changelog _deb_trailer REGEX "^ -- " LIMIT_COUNT 1)
string(REGEX REPLACE "^ -- (.*>)  .*$" "\\1" SLERPVIZ_PACKAGE_MAINTAINER "${_deb_trailer}")
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -E copy ${_deb_dir}/changelog ${PROJECT_BINARY_DIR}/changelog
  COMMAND gzip -9nf ${PROJECT_BINARY_DIR}/changelog
  DEPENDS ${_deb_dir}/changelog
  COMMENT "changelog.gz for the Debian package"
  VERBATIM)
add_custom_target(slerpviz_deb_changelog ALL DEPENDS ${PROJECT_BINARY_DIR}/changelog.gz)
install(FILES ${_deb_dir}/copyright ${PROJECT_BINARY_DIR}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(SLERPVIZ_WITH_GL)
  install(DIRECTORY shaders/ DESTINATION ${SLERPVIZ_DATA_INSTALL_DIR}/shaders)
  install(DIRECTORY assets/lessons/ DESTINATION ${SLERPVIZ_DATA_INSTALL_DIR}/lessons)
  # The JSON Schemas of the scene and deck formats, for editors and course scripts.
  install(DIRECTORY assets/schema/ DESTINATION ${SLERPVIZ_DATA_INSTALL_DIR}/schema)
  install(FILES assets/airplane.obj assets/airplane.mtl DESTINATION ${SLERPVIZ_DATA_INSTALL_DIR})
  install(FILES assets/slerpviz.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES assets/slerpviz.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES assets/slerpviz.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
endif()

# The Debian package. Depends: what dpkg-shlibdeps finds the executable linked against, plus what
# it opens at run time: libEGL and libOSMesa are dlopened (src/context/backends.cpp), Mesa's
# software rasteriser draws where there is no GPU driver, DejaVu Sans is the font asked for.
set(CPACK_PACKAGE_NAME slerpviz)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${SLERPVIZ_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${SLERPVIZ_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "visualizer of SLERP vs LERP for rotations")
# The extended description, in lines within Debian's 80 columns (lintian), as dpkg shows them.
set(CPACK_PACKAGE_DESCRIPTION "An interactive OpenGL visualizer and a headless renderer that show why
spherical linear interpolation (SLERP) of rotations beats linear
interpolation (LERP), for lectures and course test suites.")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libgl1-mesa-dri, fonts-dejavu-core")
if(SLERPVIZ_HAVE_OSMESA)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6, ffmpeg")
else()
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg") # built without OSMesa: nothing would open it
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)
