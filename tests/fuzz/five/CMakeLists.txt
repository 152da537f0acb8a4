ethoarena_fuzz(five_fll_fuzz
  SOURCES fll_fuzz.cpp
  LIBS ethoarena_five
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/five/fuzz)
ethoarena_fuzz(five_rule_table_fuzz
  SOURCES rule_table_fuzz.cpp
  LIBS ethoarena_five
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/five/fuzz_csv)
