# covernet_geometry: points and straight-line motion.
covernet_layer(NAME covernet_geometry DIR core/geometry
)
