# The Qt 6 desktop application comes with the GUI issue. Qt 6 is found in cmake/Dependencies.cmake.
