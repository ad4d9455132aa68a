# A tiny outside project: finds an installed (or build-tree) GranOO and links its libraries.
cmake_minimum_required(VERSION 3.20)
project(GranOOConsumer LANGUAGES CXX)
find_package(GranOO REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE GranOO::Geometrical GranOO::Util)
