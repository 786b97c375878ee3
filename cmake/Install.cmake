# `cmake --install` and `cpack -G DEB`: the program, the data it reads at run time (found relative
# to the executable: src/io/data_dir.hpp), a desktop entry, its icon and a man page made from the
# program's own --help at build time.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(SLERPVIZ_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/slerpviz)

add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/slerpviz.1.gz
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/cmake/make_manpage.py $<TARGET_FILE:slerpviz>
          ${PROJECT_BINARY_DIR}/slerpviz.1.gz
  DEPENDS slerpviz ${PROJECT_SOURCE_DIR}/cmake/make_manpage.py
  COMMENT "man page: slerpviz.1.gz from slerpviz --help"
  VERBATIM)
add_custom_target(slerpviz_manpage ALL DEPENDS ${PROJECT_BINARY_DIR}/slerpviz.1.gz)

install(TARGETS slerpviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_BINARY_DIR}/slerpviz.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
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
set(CPACK_PACKAGE_CONTACT "The slerpviz authors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "visualizer of SLERP vs LERP for rotations")
set(CPACK_PACKAGE_DESCRIPTION "An interactive OpenGL visualizer and a headless renderer that show \
why spherical linear interpolation (SLERP) of rotations beats linear interpolation (LERP), for \
lectures and course test suites.")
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
