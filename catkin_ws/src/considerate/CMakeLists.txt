# Kept for catkin compatibility. The nodes are Rust binaries built by Cargo (see setup.sh,
# which links them into bin/); nothing here needs a catkin build.
cmake_minimum_required(VERSION 3.0.2)
project(considerate)
find_package(catkin REQUIRED)
catkin_package()
