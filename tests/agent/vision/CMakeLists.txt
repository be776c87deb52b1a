# Unit tests of the robot's vision: post-processing, model loading and its errors; and one
# end-to-end case that renders frames (the only one here that links render/).
foreach(test camera_pose heatmap_peaks segmentation vision vision_network)
  adultsim_test(agent_vision_${test}_test SOURCES ${test}_test.cpp LIBS agent_vision)
endforeach()

find_package(OpenCV REQUIRED COMPONENTS core)
target_link_libraries(agent_vision_vision_network_test PRIVATE opencv_core)
target_include_directories(agent_vision_vision_network_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

if(TARGET render)
  adultsim_test(agent_vision_end_to_end_test SOURCES vision_end_to_end_test.cpp LIBS agent_vision render world)
endif()
