target_sources(kitchensim_perception PRIVATE
)
