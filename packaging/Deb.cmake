# CPack: one Debian package "wsistack" with both programs. Run cpack -G DEB in the build folder.
# Library dependencies come from dpkg-shlibdeps (package dpkg-dev); what the programs load at run
# time without linking it is listed by hand below.
set(CPACK_PACKAGE_NAME wsistack)
set(CPACK_PACKAGE_VENDOR "WSIStack developers")
set(CPACK_PACKAGE_CONTACT "${WSI_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "regional registration of serial whole-slide image stacks")
if(WSI_BUILD_GUI)
  set(WSI_DEB_CONTENTS "This package contains the desktop application (wsistack) and the\n\
command-line program (wsistack-cli) for batch work.")
else()
  set(WSI_DEB_CONTENTS "This package contains the command-line program (wsistack-cli) only\n\
(built without the desktop application).")
endif()
set(CPACK_PACKAGE_DESCRIPTION
  "WSIStack aligns a stack of consecutive whole-slide images (serial tissue\n\
sections) around a region of interest, typically one blood vessel: a rigid\n\
whole-tissue registration, then a coarse-to-fine regional registration of the\n\
vessel that copes with tears, folds and other sectioning artefacts, and an\n\
optional affine mutual-information refinement. It reports the alignment\n\
quality, stacks the lumen masks into a 3D vessel surface and exports the\n\
registered stacks (TIFF, OME-TIFF), the transforms and the meshes.\n\
.\n\
${WSI_DEB_CONTENTS}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)            # wsistack_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded as plug-ins, so dpkg-shlibdeps cannot see them: Qt's SVG icon engine and image plug-in
# (the window icon is an SVG).
if(WSI_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
  # CJK glyphs for the Chinese translation, Qt's own strings (qtbase_*.qm, loaded from Qt's
  # translations folder by ui/main/Language.cpp), and Mesa's software OpenGL for the 3D view.
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk, qt6-translations-l10n, libgl1-mesa-dri")
endif()
# transformix applies the exported elastix TransformParameters files.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "elastix")

include(CPack)
