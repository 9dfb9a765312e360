# (DDS layer: filled in by the DDS work)
