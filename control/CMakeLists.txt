# kitchensim_control: the discrete-continuous control of the paper (sections 3 and 4): fuzzy
# quality, Primitive Skills with efficiency and affinity, Petri-net tasks, the decision unit and
# the arm controllers. No Bullet, no Embree: it runs on recorded data exactly as on simulated data.
add_library(kitchensim_control)
kitchensim_target_defaults(kitchensim_control)
# perception's measurement types (estimates with their quality features) are control's inputs
target_link_libraries(kitchensim_control PUBLIC kitchensim_common kitchensim_perception
                      PkgConfig::FUZZYLITE Eigen3::Eigen)
add_subdirectory(fuzzy)
add_subdirectory(skills)
add_subdirectory(petri)
add_subdirectory(decision)
add_subdirectory(arm)
add_subdirectory(task)
