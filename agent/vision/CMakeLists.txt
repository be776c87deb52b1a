# agent_vision: the robot's vision (ONNX network through OpenCV DNN, heatmap and segmentation
# post-processing, projection through robots/camera). Links OpenCV core and dnn only:
# no render/, world/, Bullet or OSMesa, like the rest of agent/.
find_package(OpenCV REQUIRED COMPONENTS core dnn)

add_library(agent_vision
  camera_pose.cpp
  heatmap_peaks.cpp
  network_input.cpp
  onnx_info.cpp
  segmentation.cpp
  vision.cpp
  vision_network.cpp
)
target_include_directories(agent_vision PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(agent_vision SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(agent_vision PUBLIC robots Eigen3::Eigen PRIVATE opencv_core opencv_dnn)
