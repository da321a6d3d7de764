# "Did you mean": the edit distance and its threshold (CSC8503/Text).
ncl_add_test_area(TextTests EditDistanceTests.cpp)
target_link_libraries(TextTests PRIVATE CSC8503Text)
