target_sources(kitchensim_sim PRIVATE
  bullet_world.cpp
  collision_shapes.cpp
  physics_monitor.cpp
  physics_world.cpp
)
