target_sources(kitchensim_control PRIVATE
  rule_base.cpp
  rule_file_checks.cpp
)
