# A program that embeds the installed library:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<the install prefix>
cmake_minimum_required(VERSION 3.16)
project(ssao_embed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ssao 0.1 CONFIG REQUIRED)

add_executable(embed main.cpp)
target_compile_options(embed PRIVATE -Wall -Wextra)
target_link_libraries(embed PRIVATE ssao::ssao)
