# control/task: the task engine. A vocabulary (controllers, conditions, effects, events) that task
# files bind; the task definition and model; the executive that runs a task tick by tick: the
# discrete layer (readings -> efficiency, guards, the decision unit) and the continuous layer
# (each skill's hybrid motion -> joint commands), on perception's estimates and the joint state.
target_sources(kitchensim_control PRIVATE
  parameters.cpp
  task_definition.cpp
  task_executive.cpp
  task_model.cpp
  start_posture.cpp
  held_object_estimate.cpp
  target_estimate.cpp
  task_resources.cpp
  touch_probe.cpp
  vocabulary.cpp
  vocabulary/arm_controllers.cpp
  vocabulary/conditions.cpp
  vocabulary/effects.cpp
  vocabulary/hand_controllers.cpp
  vocabulary/look_controllers.cpp
)
