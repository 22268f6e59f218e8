find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(agent)
add_subdirectory(runner)
add_subdirectory(sim)
add_subdirectory(reports)
