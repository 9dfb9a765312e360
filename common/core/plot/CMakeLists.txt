# covernet_plot: SVG charts.
covernet_layer(NAME covernet_plot DIR core/plot
  SOURCES
    svg_chart.cpp
  DEPS covernet_io
)
