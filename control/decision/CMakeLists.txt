target_sources(kitchensim_control PRIVATE
  decision_record.cpp
  decision_unit.cpp
)
