# Desktop integration and the Debian package: `cpack -G DEB` in the build directory.
include(GNUInstallDirs)

configure_file(io.github.chaoreo.Chaoreo.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/io.github.chaoreo.Chaoreo.metainfo.xml @ONLY)
install(FILES io.github.chaoreo.Chaoreo.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/io.github.chaoreo.Chaoreo.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES chaoreo.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES chaoreo-mime.xml RENAME chaoreo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES chaoreo-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The demo's dance take and its attribution; ui/app/demo_files.cpp finds them beside the
# executable (bin/../share/chaoreo/demo).
install(FILES ${PROJECT_SOURCE_DIR}/resources/demo/salsa-61_10-follow.bvh
              ${PROJECT_SOURCE_DIR}/resources/demo/SOURCE.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/chaoreo/demo)
# The user guide and the pages it links to, read by Help > User Guide (ui/help/user_guide_window).
file(GLOB chaoreo_doc_pages ${PROJECT_SOURCE_DIR}/docs/*.md)
file(GLOB chaoreo_doc_images ${PROJECT_SOURCE_DIR}/docs/images/*.png)
install(FILES ${chaoreo_doc_pages} DESTINATION ${CMAKE_INSTALL_DATADIR}/chaoreo/docs)
install(FILES ${chaoreo_doc_images} DESTINATION ${CMAKE_INSTALL_DATADIR}/chaoreo/docs/images)

set(CPACK_PACKAGE_NAME chaoreo)
set(CPACK_PACKAGE_VENDOR "Chaoreo developers")
set(CPACK_PACKAGE_CONTACT "Chaoreo developers <chaoreo@example.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# dpkg-shlibdeps derives the library dependencies (Qt 6, Assimp, libsndfile1, libaubio5,
# librubberband2, ...) from the binaries; the sound libraries are named too (below), so the
# list says what the music needs even if a link changes.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The OpenGL driver and the demo's extra BVH captures (assimp-testmodels) are not linked
# libraries. FFmpeg's libraries
# are linked (shlibdeps finds them too) but named as well: Export Video and render-video need
# libavcodec59's libx264 encoder at run time, which Debian's build of it brings. The editor
# plays its sound track with Qt Multimedia, whose FFmpeg backend is a plugin loaded at run time
# from libqt6multimedia6 (linked too, named for the plugin).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libgl1-mesa-dri, qt6-qpa-plugins, libavcodec59, libavformat59, libswscale6, libswresample4, libqt6multimedia6, libsndfile1, libaubio5, librubberband2")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "assimp-testmodels")
include(CPack)
