polywear_add_plugin(kth SOURCES kth_wear.cpp LINK_MECHANICS)
