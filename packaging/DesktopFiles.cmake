# The desktop integration of the GUI: .desktop entry, AppStream metainfo, hicolor icons (the SVG,
# and PNGs rendered from it at build time by a tiny Qt tool — no rsvg-convert/inkscape needed).
set(WSI_ICON_SVG ${CMAKE_SOURCE_DIR}/resources/icons/${WSI_APP_ID}.svg)
set(WSI_ICON_SIZES 16 22 24 32 48 64 128 256)
list(JOIN WSI_ICON_SIZES " " WSI_ICON_SIZES_TEXT)

add_executable(wsistack_render_icon ${CMAKE_CURRENT_SOURCE_DIR}/tools/RenderIcon.cpp)
target_link_libraries(wsistack_render_icon PRIVATE Qt6::Svg Qt6::Gui)
wsi_set_warnings(wsistack_render_icon)

set(WSI_ICON_DIR ${CMAKE_CURRENT_BINARY_DIR}/icons)
set(WSI_ICON_PNGS)
foreach(size IN LISTS WSI_ICON_SIZES)
  list(APPEND WSI_ICON_PNGS ${WSI_ICON_DIR}/${size}x${size}.png)
endforeach()
add_custom_command(OUTPUT ${WSI_ICON_PNGS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${WSI_ICON_DIR}
  COMMAND wsistack_render_icon ${WSI_ICON_SVG} ${WSI_ICON_DIR} ${WSI_ICON_SIZES}
  DEPENDS wsistack_render_icon ${WSI_ICON_SVG}
  COMMENT "Rendering the application icon (${WSI_ICON_SIZES_TEXT} px)" VERBATIM)
add_custom_target(wsistack_icons ALL DEPENDS ${WSI_ICON_PNGS})

set(WSI_HICOLOR ${CMAKE_INSTALL_DATADIR}/icons/hicolor)
install(FILES ${WSI_ICON_SVG} DESTINATION ${WSI_HICOLOR}/scalable/apps)
foreach(size IN LISTS WSI_ICON_SIZES)
  install(FILES ${WSI_ICON_DIR}/${size}x${size}.png DESTINATION ${WSI_HICOLOR}/${size}x${size}/apps
          RENAME ${WSI_APP_ID}.png)
endforeach()

install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/${WSI_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${WSI_APP_ID}.metainfo.xml.in
               ${CMAKE_CURRENT_BINARY_DIR}/${WSI_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${WSI_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
