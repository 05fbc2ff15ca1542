# An outside project using the installed gaitopt package:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<gaitopt install prefix>
cmake_minimum_required(VERSION 3.20)
project(gaitopt_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(gaitopt 0.2 REQUIRED)

add_executable(gait_consumer main.cpp)
target_link_libraries(gait_consumer PRIVATE gaitopt::optimizers gaitopt::results)

# An optimizer of this project in gaitopt's campaigns (registered with gaitopt's registry).
add_executable(campaign_consumer campaign.cpp)
target_link_libraries(campaign_consumer PRIVATE gaitopt::experiments)
