# A project outside demsph that uses its installed package (verification/project/install_test.cmake builds it
# against `cmake --install`'s tree): find_package(demsph) and the namespaced targets, nothing else.
cmake_minimum_required(VERSION 3.25)
project(demsph_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(demsph 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE demsph::geometry demsph::kernels)
