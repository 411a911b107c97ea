polywear_add_plugin(brr SOURCES brr_wear.cpp)
