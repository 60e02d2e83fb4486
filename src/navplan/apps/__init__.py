"""Apps on top of the pipeline: the `navplan` CLI, the HTTP service, pictures."""
