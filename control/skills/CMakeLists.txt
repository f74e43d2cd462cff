target_sources(kitchensim_control PRIVATE
  affinity.cpp
  efficiency.cpp
  memory_factor.cpp
  skill_library.cpp
  skill_state.cpp
)
