"""The base every layer reads: the domain's words, the configuration, errors, the package's
files, atomic writes, caches, devices, progress bars, provenance and the collector's pause."""
