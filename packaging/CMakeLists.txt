# Packaging: install rules for everything that is not a binary (desktop entry, AppStream metainfo,
# icons, man pages, copyright, the user docs) and the CPack configuration of the Debian package.
#   cmake --install build/x --prefix /usr      # GNUInstallDirs layout
#   (cd build/x && cpack -G DEB)               # -> wsistack_<version>_<arch>.deb
# scripts/ci-package.sh builds the package and checks it.
include(GNUInstallDirs)

set(WSI_APP_ID io.github.wsistack.WSIStack)
set(WSI_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/wsistack)  # the package's name, not the project's
set(WSI_PACKAGE_MAINTAINER "WSIStack developers <wsistack@invalid>"
    CACHE STRING "Maintainer field of the Debian package (name <email>)")

# Man pages, compressed as Debian policy wants them (gzip -9n: reproducible).
set(WSI_MAN_PAGES wsistack-cli.1)
if(WSI_BUILD_GUI)
  list(APPEND WSI_MAN_PAGES wsistack.1)
endif()
set(WSI_MAN_OUTPUTS)
foreach(page IN LISTS WSI_MAN_PAGES)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/man/${page})
  add_custom_command(OUTPUT ${out}.gz
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/man/${page} ${out}
    COMMAND gzip -9nf ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/man/${page}
    COMMENT "Compressing the man page ${page}" VERBATIM)
  list(APPEND WSI_MAN_OUTPUTS ${out}.gz)
endforeach()
add_custom_target(wsistack_man ALL DEPENDS ${WSI_MAN_OUTPUTS})
install(FILES ${WSI_MAN_OUTPUTS} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES copyright DESTINATION ${WSI_DOC_DIR})
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs/user-guide.md ${CMAKE_SOURCE_DIR}/docs/cli.md
              ${CMAKE_SOURCE_DIR}/docs/file-formats.md ${CMAKE_SOURCE_DIR}/docs/benchmark.md DESTINATION ${WSI_DOC_DIR})
# Pages written by other parts of the project, installed once they exist (checked at configure time).
foreach(doc export.md lumen-and-mesh.md)
  if(EXISTS ${CMAKE_SOURCE_DIR}/docs/${doc})
    install(FILES ${CMAKE_SOURCE_DIR}/docs/${doc} DESTINATION ${WSI_DOC_DIR})
  endif()
endforeach()
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/images DESTINATION ${WSI_DOC_DIR} FILES_MATCHING PATTERN "*.png")

if(WSI_BUILD_GUI)
  include(${CMAKE_CURRENT_SOURCE_DIR}/DesktopFiles.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/Deb.cmake)
