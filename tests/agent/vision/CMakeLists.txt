# Unit tests of the robot's vision: post-processing, model loading and its errors; and one
# end-to-end case that renders frames (the only one here that links render/).
foreach(test camera_pose heatmap_peaks network_input segmentation vision vision_network)
  adultsim_test(agent_vision_${test}_test SOURCES ${test}_test.cpp LIBS agent_vision)
endforeach()

# the network input is checked against OpenCV's own resize and blob, as training makes them
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
target_link_libraries(agent_vision_vision_network_test PRIVATE opencv_core)
target_link_libraries(agent_vision_network_input_test PRIVATE opencv_core opencv_imgproc opencv_dnn)
foreach(test vision_network network_input)
  target_include_directories(agent_vision_${test}_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endforeach()

if(TARGET render)
  adultsim_test(agent_vision_end_to_end_test SOURCES vision_end_to_end_test.cpp LIBS agent_vision render world)
endif()
