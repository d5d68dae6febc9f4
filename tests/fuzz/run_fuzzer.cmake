# Runs one libFuzzer harness for a bounded time on a scratch copy of its seed corpus.
# -D HARNESS=<exe> CORPUS=<seed dir> SCRATCH=<work dir> SECONDS=<n>
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH}/corpus ${SCRATCH}/artifacts)
file(GLOB seeds ${CORPUS}/*)
if(seeds)
    file(COPY ${seeds} DESTINATION ${SCRATCH}/corpus)
endif()
execute_process(
    COMMAND ${HARNESS} -max_total_time=${SECONDS} -rss_limit_mb=2048 -timeout=10
            -print_final_stats=1 -artifact_prefix=${SCRATCH}/artifacts/ ${SCRATCH}/corpus
    RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${HARNESS} failed (exit ${rc}); reproducer in ${SCRATCH}/artifacts/")
endif()
