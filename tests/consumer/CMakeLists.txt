# A program outside the hnav tree that uses the installed package, as a user's project would
# (scripts/check-install builds it against a fresh `cmake --install`).
cmake_minimum_required(VERSION 3.25)
project(hnav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(hnav 0.1 CONFIG REQUIRED COMPONENTS core tsp)
add_executable(hnav_consumer main.cpp)
target_link_libraries(hnav_consumer PRIVATE hnav::core hnav::tsp)
