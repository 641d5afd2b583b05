# The MuJoCo engine. MuJoCo stays PRIVATE: only mujoco/*.cpp include its headers, so nothing
# that links tramp_mujoco sees MuJoCo. An imported target's include directories are system
# includes, so -Wall -Wextra -Wpedantic report only our code.
add_library(tramp_mujoco
  mujoco_engine.cpp
  mujoco_model.cpp
  registration.cpp
)
target_link_libraries(tramp_mujoco
  PUBLIC tramp_core
  PRIVATE tramp_options mujoco::mujoco)
