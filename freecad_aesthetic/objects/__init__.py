"""Document objects (FeaturePython proxies) and their make_*() functions; no GUI import."""
