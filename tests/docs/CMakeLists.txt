# The documentation's code is tested (toolchain/doc_snippets.py says how each fence tag is
# treated): README.md and docs/*.md.
#   ```cpp     compiled with the project's warnings: a block with main() is built and run as
#              docs.cpp.<doc>_<line> (exit status 0 passes), any other block is compiled into the
#              doc_snippets library; both are part of the build, and docs.cpp_snippets_build
#              builds them again under ctest.
#   ```console run by docs.console.<doc> with this build's imu-sim; output compared exactly.
#   docs.lint  every fence tag known, no '$ ' prompt outside a console block, every imu-sim
#              invocation in console and sh blocks and inline code names real options.
# The blocks are extracted at configure time; editing a document re-runs the configuration.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(doc_tool ${PROJECT_SOURCE_DIR}/toolchain/doc_snippets.py)
file(GLOB doc_pages CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/docs/*.md)
set(doc_files README.md ${doc_pages})
set(snippet_dir ${CMAKE_CURRENT_BINARY_DIR}/snippets)

set(doc_paths "")
foreach(doc ${doc_files})
    list(APPEND doc_paths ${PROJECT_SOURCE_DIR}/${doc})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${doc_paths} ${doc_tool})
execute_process(
    COMMAND ${Python3_EXECUTABLE} ${doc_tool} extract --root ${PROJECT_SOURCE_DIR}
            --out ${snippet_dir} ${doc_files}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE extract_rc)
if(NOT extract_rc EQUAL 0)
    message(FATAL_ERROR "doc_snippets.py extract failed (${extract_rc})")
endif()
include(${snippet_dir}/snippets.cmake)

# What a snippet may use: everything a host program of this project can link.
set(doc_snippet_libs imu_sim_lib hal_host firmware_app mpu6050_attitude::fusion mpu6050_attitude::driver mpu6050_attitude_warnings)

set(doc_snippet_targets "")
if(DOC_SNIPPET_LIBRARY)
    add_library(doc_snippets OBJECT ${DOC_SNIPPET_LIBRARY})
    # tests/consumer: the platform.h and attitude.hpp of the README's library example.
    target_include_directories(doc_snippets PRIVATE ${PROJECT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/tests/consumer)
    target_link_libraries(doc_snippets PRIVATE ${doc_snippet_libs})
    list(APPEND doc_snippet_targets doc_snippets)
endif()
set(doc_program_tests "")
foreach(source ${DOC_SNIPPET_PROGRAMS})
    get_filename_component(name ${source} NAME_WE)
    add_executable(doc_${name} ${source})
    target_include_directories(doc_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(doc_${name} PRIVATE ${doc_snippet_libs})
    list(APPEND doc_snippet_targets doc_${name})
    add_test(NAME docs.cpp.${name} COMMAND doc_${name})
    list(APPEND doc_program_tests docs.cpp.${name})
endforeach()
# Builds every snippet target again (a no-op after a good build): a snippet that no longer
# compiles fails here, and the programs' tests, which require this one, are then not run on a
# binary left from an earlier build.
if(doc_snippet_targets)
    add_test(NAME docs.cpp_snippets_build
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${doc_snippet_targets})
    set_tests_properties(docs.cpp_snippets_build PROPERTIES LABELS "unit;docs"
                         FIXTURES_SETUP doc_snippets_built)
endif()
foreach(t ${doc_program_tests})
    set_tests_properties(${t} PROPERTIES LABELS "unit;docs" FIXTURES_REQUIRED doc_snippets_built)
endforeach()

add_test(NAME docs.lint
         COMMAND Python3::Interpreter ${doc_tool} lint --imu-sim $<TARGET_FILE:imu-sim>
                 --root ${PROJECT_SOURCE_DIR} ${doc_files})
set_tests_properties(docs.lint PROPERTIES LABELS "unit;docs"
                     PASS_REGULAR_EXPRESSION "docs lint: [0-9]+ documents, 0 problems")
foreach(doc ${DOC_CONSOLE_DOCS})
    get_filename_component(stem ${doc} NAME_WE)
    add_test(NAME docs.console.${stem}
             COMMAND Python3::Interpreter ${doc_tool} run --imu-sim $<TARGET_FILE:imu-sim>
                     --root ${PROJECT_SOURCE_DIR} --scratch ${CMAKE_CURRENT_BINARY_DIR}/run ${doc})
    set_tests_properties(docs.console.${stem} PROPERTIES LABELS "unit;docs"
                         PASS_REGULAR_EXPRESSION "docs console: 0 failed")
endforeach()

# The checks themselves can fail (tests/docs/probes holds one document of each kind of fault).
set(probe_dir ${CMAKE_CURRENT_SOURCE_DIR}/probes)
add_test(NAME docs.lint_flags_unknown_tags_prompts_and_options
         COMMAND Python3::Interpreter ${doc_tool} lint --imu-sim $<TARGET_FILE:imu-sim>
                 --root ${probe_dir} lint.md)
set_tests_properties(docs.lint_flags_unknown_tags_prompts_and_options PROPERTIES
    LABELS "unit;docs"
    PASS_REGULAR_EXPRESSION
    "lint.md:5: fence tag 'bash'.*lint.md:12: a '\\$ ' command line outside.*lint.md:15: 'imu-sim eval --bogus'.*lint.md:19: 'imu-sim frobnicate'.*lint.md:25: .firmware/app/no_such_part.hpp. names firmware/app/no_such_part.hpp, which is not in the repository.*1 documents, 5 problems")
add_test(NAME docs.console_flags_other_output_and_failures
         COMMAND Python3::Interpreter ${doc_tool} run --imu-sim $<TARGET_FILE:imu-sim>
                 --root ${probe_dir} --scratch ${CMAKE_CURRENT_BINARY_DIR}/probe_run console.md)
set_tests_properties(docs.console_flags_other_output_and_failures PROPERTIES
    LABELS "unit;docs"
    PASS_REGULAR_EXPRESSION
    "console.md:6: .*printed other output.*console.md:8: .*exited with status 1.*docs console: 2 failed")
# A C++ block that does not compile fails with a message naming the document and its line.
add_test(NAME docs.cpp_errors_name_the_document_line
         COMMAND ${CMAKE_COMMAND} -DPYTHON=$<TARGET_FILE:Python3::Interpreter> -DTOOL=${doc_tool}
                 -DPROBES=${probe_dir} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/probe_cpp
                 -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cpp_probe.cmake)
set_tests_properties(docs.cpp_errors_name_the_document_line PROPERTIES LABELS "unit;docs")
