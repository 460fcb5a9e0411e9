cmake_minimum_required(VERSION 3.22)
project(unknown_component LANGUAGES CXX)
find_package(sipline REQUIRED COMPONENTS taylor warpdrive)
