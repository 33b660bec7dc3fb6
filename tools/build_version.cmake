# Run at every build (cmake -P): writes OUT with the source tree's `git describe --always --dirty`
# ("unknown" without git or outside a repository, as in a tarball), rewriting it only when it
# changed, so that a commit or an edit updates the version without recompiling anything else.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR version STREQUAL "")
  set(version "unknown")
endif()
set(text "#define OREHOLD_GIT_DESCRIBE \"${version}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
