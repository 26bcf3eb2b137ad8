ringtwist_test(io_engine_case_file_test engine_case_file_test.cpp LIBS ringtwist::io)
ringtwist_test(io_study_case_test study_case_test.cpp LIBS ringtwist::io)
ringtwist_test(io_area_matrix_io_test area_matrix_io_test.cpp LIBS ringtwist::io)
ringtwist_test(io_ring_case_bore_test ring_case_bore_test.cpp LIBS ringtwist::io)
