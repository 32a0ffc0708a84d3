# Shell completions, generated from the built binary's command table (`rotkit __commands`) by
# generate.sh, so they list exactly the subcommands and options rotkit has.
include(GNUInstallDirs)
set(ROTKIT_COMPLETIONS_DIR ${PROJECT_BINARY_DIR}/completions CACHE INTERNAL "generated completions")
set(outputs ${ROTKIT_COMPLETIONS_DIR}/rotkit.bash ${ROTKIT_COMPLETIONS_DIR}/_rotkit
            ${ROTKIT_COMPLETIONS_DIR}/rotkit.fish)
add_custom_command(OUTPUT ${outputs}
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate.sh $<TARGET_FILE:rotkit> ${ROTKIT_COMPLETIONS_DIR}
  DEPENDS rotkit ${CMAKE_CURRENT_SOURCE_DIR}/generate.sh
  COMMENT "Generating the bash, zsh and fish completions from rotkit __commands"
  VERBATIM)
add_custom_target(completions ALL DEPENDS ${outputs})

install(FILES ${ROTKIT_COMPLETIONS_DIR}/rotkit.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME rotkit)
install(FILES ${ROTKIT_COMPLETIONS_DIR}/_rotkit DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
install(FILES ${ROTKIT_COMPLETIONS_DIR}/rotkit.fish
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
