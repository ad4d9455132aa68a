// placeholder until libGeometrical is written
