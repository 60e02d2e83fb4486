"""The registers of users' instructions (:mod:`navplan.data.forms`): how one example's clauses,
each already worded for its register, become one instruction. ``plain`` clauses joined into
sentences, ``terse`` ("out L, 3rd R"), ``polite``, ``lowercase``, ``typos`` (a letter dropped,
swapped or doubled in a few words), ``long`` (several sentences and an aside), ``spoken``
(fillers, restarts, no punctuation) and ``non-native`` (worded by the clauses themselves,
joined as plain).
"""
from __future__ import annotations

import random
import re

REGISTERS = ("plain", "terse", "polite", "lowercase", "typos", "long", "spoken", "non-native")

POLITE_PREFIX = ("could you please ", "please ", "would you mind helping me: ",
                 "hi! could you ", "excuse me, could you ", "if you don't mind, ")
POLITE_SUFFIX = (" please", ", thank you", ". thanks!", ", thanks a lot", "")
ASKING = ("can ", "could ", "where ", "how ", "i'm ", "i need", "would ")
LONG_ASIDES = ("It's not far from here.", "It only takes a minute.", "You can't miss it.",
               "Thanks a lot for your help.", "I hope that makes sense.")
FILLERS = ("uh", "um", "like", "you know", "so", "okay so", "er")


def _sentence(text: str) -> str:
    text = text.strip()
    return text[:1].upper() + text[1:]


def _join_plain(parts: list[str], rng: random.Random) -> str:
    text = ""
    for k, p in enumerate(parts):
        if not k:
            text = _sentence(p)
            continue
        sep = rng.choices((". ", ", ", ", then ", " and ", " then "), (4, 3, 2, 2, 1))[0]
        text += sep + (_sentence(p) if sep == ". " else p)
    return text if text.endswith(("?", "!", ".")) else text + "."


def _typos(text: str, rng: random.Random) -> str:
    words = text.split(" ")
    spots = [i for i, w in enumerate(words) if re.fullmatch(r"[A-Za-z]{4,}[.,?]?", w)]
    for i in rng.sample(spots, min(len(spots), rng.randint(1, 3))):
        w = words[i]
        tail = w[-1] if w[-1] in ".,?" else ""
        core = w[:-1] if tail else w
        j = rng.randrange(1, len(core) - 1)
        how = rng.choice(("drop", "swap", "double"))
        if how == "drop":
            core = core[:j] + core[j + 1:]
        elif how == "swap":
            core = core[:j] + core[j + 1] + core[j] + core[j + 2:]
        else:
            core = core[:j] + core[j] + core[j:]
        words[i] = core + tail
    return " ".join(words)


def _spoken(parts: list[str], rng: random.Random) -> str:
    out = []
    for k, p in enumerate(parts):
        words = re.sub(r"[.,?!:]", "", p.lower()).split()
        if rng.random() < 0.4:
            words.insert(rng.randrange(len(words) + 1), rng.choice(FILLERS))
        if rng.random() < 0.25 and len(words) > 2:       # a restart: "go go out"
            words = words[:rng.randint(1, 2)] + words
        out.append(" ".join(words))
    glue = (" and ", " and then ", " then ", " ")
    text = rng.choice(FILLERS) + " " + out[0] if rng.random() < 0.4 else out[0]
    for p in out[1:]:
        text += rng.choice(glue) + p
    return text


def render(parts: list[str], register: str, rng: random.Random) -> str:
    """The clauses' words (each already worded for ``register``) as one instruction."""
    if register == "terse":
        return rng.choice((", ", ", ", " - ", " then ", "; ")).join(parts)
    if register == "spoken":
        return _spoken(parts, rng)
    if register == "long":
        sents = [_sentence(p) + ("" if p.endswith(("?", ".")) else ".") for p in parts]
        if len(sents) > 1:
            sents[1] = "After that, " + sents[1][:1].lower() + sents[1][1:]
        if rng.random() < 0.7:
            sents.insert(rng.randint(1, len(sents)), rng.choice(LONG_ASIDES))
        return " ".join(sents)
    text = _join_plain(parts, rng)
    if register == "polite":
        body = text[:1].lower() + text[1:]
        # a request that is already a question ("can you show me ...") takes no "could you"
        asked = body.startswith(ASKING)
        text = _sentence(rng.choice(("excuse me, ", "sorry, ", "hi, ") if asked else POLITE_PREFIX)
                         + body)
        tail = rng.choice(POLITE_SUFFIX)
        if tail:
            text = text.rstrip(".?") + tail
    elif register == "lowercase":
        text = text.lower()
    elif register == "typos":
        text = _typos(text, rng)
    return text
