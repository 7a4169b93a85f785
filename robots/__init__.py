"""Robot and object URDFs, collision spheres and scene files: package data of smmp."""
