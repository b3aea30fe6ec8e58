"""The YAML dumper for files the driver writes: the layer library's style (one table row per line)."""

from subsume.layer import _LayerDumper as Dumper  # noqa: F401  (one style for every layer/stack file)
