"""Instruction tokenization as in Zang et al. (2018).

Lower-case; split ``office-12`` / ``office12`` into ``office 12``; split punctuation; fix the
typos their pre-processing fixes. Tokens are kept as written unless a model was trained with
``Config.lemmatize`` (then :func:`lemmatize` runs on them when they are turned into ids). Zang
et al. lemmatize with NLTK's WordNet, whose data is a separate download; lemminflect ships its
tables in its package-index wheel, and its noun lemmas play the part of WordNet's default
(noun) lemmatization.
"""
from __future__ import annotations

import re
from functools import lru_cache

# Whole-token typo fixes (Zang et al.'s list). Applied after lower-casing and splitting.
TYPO_FIXES = {
    "rom": "room",
    "roo": "room",
    "gout": "go out",
    "halway": "hallway",
    "offic": "office",
    "iffice": "office",
    "leftt": "left",
    "pas": "pass",
    "immeidately": "immediately",
}
# Fixes that must run on the raw text because the typo spans a hyphen: "office-o" means office 0.
_PRE_FIXES = [
    (re.compile(r"\boffice-o\b"), "office 0"),
    (re.compile(r"\bhall-o\b"), "hall 0"),
]
_WORD_NUMBER = re.compile(r"([a-z]+)-?(\d+)")  # office-12, office12 -> office 12
_TOKEN = re.compile(r"[a-z]+|\d+|[^\sa-z\d]")


def tokenize(text: str) -> list[str]:
    """Return the instruction's tokens. An empty list means there was nothing to translate."""
    s = text.lower()
    for pattern, repl in _PRE_FIXES:
        s = pattern.sub(repl, s)
    s = _WORD_NUMBER.sub(r"\1 \2", s)
    tokens: list[str] = []
    for tok in _TOKEN.findall(s):
        fixed = TYPO_FIXES.get(tok, tok)
        tokens.extend(fixed.split())
    return tokens


def lemmatize(tokens: list[str]) -> list[str]:
    """Each token's noun lemma (``doors`` -> ``door``); words that are no noun stay as they are
    (WordNet's noun lemmatizer would turn ``was`` into ``wa``)."""
    return [_lemma(t) for t in tokens]


@lru_cache(maxsize=100_000)
def _lemma(token: str) -> str:
    from lemminflect import getLemma  # imported on first use: most models never lemmatize
    lemmas = getLemma(token, upos="NOUN", lemmatize_oov=False)
    return lemmas[0] if lemmas else token
