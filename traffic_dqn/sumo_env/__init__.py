"""The sand-map car on SUMO road networks: the env, its scenarios, road raster and traffic."""
