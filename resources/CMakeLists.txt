# The desktop files installed with the studio (the icon and licences are also compiled into it: ui/).
install(FILES harley-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
foreach(size 16 22 24 32 48 64 128 256)
  install(FILES icons/harley-studio-${size}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME harley-studio.png)
endforeach()
install(FILES icons/harley-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
configure_file(harley-studio.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/harley-studio.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/harley-studio.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
