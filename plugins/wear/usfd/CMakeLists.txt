polywear_add_plugin(usfd SOURCES usfd_wear.cpp)
