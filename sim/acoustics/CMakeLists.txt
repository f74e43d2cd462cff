target_sources(kitchensim_sim PRIVATE
  acoustic_scene.cpp
  audio_clock.cpp
  modal_model.cpp
  room.cpp
  scene_room.cpp
  sound_event_generator.cpp
  sound_sources.cpp
)
