ringtwist_test(viz_test viz_test.cpp LIBS ringtwist::viz)
