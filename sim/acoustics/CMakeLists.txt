target_sources(kitchensim_sim PRIVATE
)
