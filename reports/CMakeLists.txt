# Comparison reports (reports/): scripts only, nothing to build. The test makes a tiny fixture
# of results (run_comparison.sh --quick: the column at dx = 0.16/0.08 m, the collapses at
# 0.16 m, coarse FEM/SPH factors of safety), builds the report from it, checks that every
# figure has data, and renders it headless with chromium when chromium is installed.
add_test(NAME report_fixture
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_report.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/report_fixture)
set_tests_properties(report_fixture PROPERTIES LABELS "quick;report" TIMEOUT 600)
