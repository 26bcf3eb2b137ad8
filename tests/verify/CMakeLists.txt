ringtwist_test(verify_cases_test verification_cases_test.cpp LIBS ringtwist::verify)
