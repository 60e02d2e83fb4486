"""Data stage: dataset files on disk -> tokens, examples with their graphs (navplan.maps),
vocabularies, word vectors, batches."""
