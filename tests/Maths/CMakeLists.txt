ncl_add_test_area(MathsTests VectorTests.cpp Matrix3Tests.cpp Matrix4Tests.cpp QuaternionTests.cpp PlaneTests.cpp SamplerTests.cpp)
