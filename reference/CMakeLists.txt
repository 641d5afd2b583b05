# The Bullet engines `bullet` (penalty ball) and `bullet_native` (Bullet's own contact). Bullet stays PRIVATE: only reference/*.cpp include its headers,
# and pkg-config's bullet-float64 adds -DBT_USE_DOUBLE_PRECISION to exactly those files (a
# double-precision header compiled against the float libraries would fail at link time).
# An imported target's include directories are system includes, so -Wall -Wextra -Wpedantic
# report only our code, not Bullet's.
add_library(tramp_reference
  bullet_penalty_engine.cpp
  bullet_native_engine.cpp
  bullet_forces.cpp
  bullet_world.cpp
  bullet_net.cpp
  bullet_ball.cpp
  bullet_version.cpp
  registration.cpp
)
target_link_libraries(tramp_reference
  PUBLIC tramp_core
  PRIVATE tramp_options PkgConfig::BULLET)
