# control/task: the task executive of the case study: the discrete layer (readings -> efficiency,
# Petri-net signals, the decision unit) and the continuous layer (each skill's hybrid motion ->
# joint commands) tick by tick, on perception's estimates and the robot's joint state.
target_sources(kitchensim_control PRIVATE
  task_executive.cpp
  touch_probe.cpp
)
