# The man page: written by hand, checked by tests/dist (renders clean, documents every option
# the binary has, its examples print what it shows).
include(GNUInstallDirs)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/rotkit.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
