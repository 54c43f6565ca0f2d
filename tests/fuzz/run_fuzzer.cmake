# Runs one libFuzzer target for SECONDS from the seed directories SEEDS (a list), new inputs into WORK/corpus
# and any crash into WORK/: cmake -DFUZZER=... -DWORK=... -DSECONDS=... -DSEEDS=a;b -P run_fuzzer.cmake
file(MAKE_DIRECTORY ${WORK}/corpus)
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536
                        -print_final_stats=1 -artifact_prefix=${WORK}/ ${WORK}/corpus ${SEEDS}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${status}); the input that did it is in ${WORK}/")
endif()
