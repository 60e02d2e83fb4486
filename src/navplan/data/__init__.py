"""Data stage: files on disk -> tokens, maps, examples, vocabularies, word vectors."""
