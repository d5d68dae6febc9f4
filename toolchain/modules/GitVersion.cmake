# git_release_version(OUT SOURCE_DIR FALLBACK)
# OUT = MAJOR.MINOR.PATCH of the newest tag vMAJOR.MINOR.PATCH reachable from HEAD in SOURCE_DIR,
# or FALLBACK when SOURCE_DIR is not a git work tree or has no such tag. Usable before project().
include_guard(GLOBAL)

function(git_release_version out source_dir fallback)
    set(version ${fallback})
    find_program(GIT_VERSION_GIT git)
    if(GIT_VERSION_GIT)
        execute_process(COMMAND ${GIT_VERSION_GIT} -C "${source_dir}" describe --tags --abbrev=0
                                --match "v[0-9]*.[0-9]*.[0-9]*"
                        OUTPUT_VARIABLE tag OUTPUT_STRIP_TRAILING_WHITESPACE
                        RESULT_VARIABLE rc ERROR_QUIET)
        if(rc EQUAL 0 AND tag MATCHES "^v([0-9]+\\.[0-9]+\\.[0-9]+)$")
            set(version ${CMAKE_MATCH_1})
        endif()
    endif()
    set(${out} ${version} PARENT_SCOPE)
endfunction()
