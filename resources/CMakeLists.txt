# Bundled resources: examples, icons.
