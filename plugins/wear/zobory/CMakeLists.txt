polywear_add_plugin(zobory SOURCES zobory_wear.cpp)
