target_sources(kitchensim_control PRIVATE
  net.cpp
  net_export.cpp
  net_loader.cpp
)
