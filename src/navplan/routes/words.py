"""The words of a route instruction made regular before it is read: ordinals written as digits
(``3rd``), numbers said as words (``three twelve`` is 312 after a room word), typing mistakes
in the words the reader looks for (``trun rigth``), fillers of speech (``uh``, ``like``), sides
said tersely (``L``, ``left hand side``), and self-corrections (``the third, no wait, the
fourth door``: the word said later replaces the one before it).

Every step works on the project's tokens (:func:`navplan.data.tokenize.tokenize`), so the
route reader and the model read the same words; the result is a list of :class:`Word`, each
remembering the token it came from (the answer's warnings name what was read only in part).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

from ..core.errors import NavplanError

from ..data.tokenize import ORDINAL_SUFFIXES, tokenize

ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
            "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11,
            "twelfth": 12, "thirteenth": 13, "fourteenth": 14, "fifteenth": 15}
UNITS = {"zero": 0, "oh": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
         "seven": 7, "eight": 8, "nine": 9}
TEENS = {"ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
         "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19}
TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70,
        "eighty": 80, "ninety": 90}
NUMBER_WORDS = {**UNITS, **TEENS, **TENS, "hundred": 100}
COUNT_WORDS = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5,
               "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10, "couple": 2,
               "once": 1, "twice": 2}

SIDES = {"left": 0, "right": 1, "l": 0, "r": 1, "lhs": 0, "rhs": 1, "lft": 0, "rgt": 1,
         "rt": 1, "lt": 0, "leftside": 0, "rightside": 1}
# sounds and words of speech that carry no route ("so", "okay", "like", "um")
FILLERS = frozenset({"uh", "uhh", "uhm", "um", "umm", "er", "erm", "ah", "eh", "hmm", "mm",
                     "okay", "ok", "alright", "well", "basically", "like", "yeah", "yes",
                     "so", "kinda", "sorta", "just", "please", "kindly", "pls", "plz",
                     "thanks", "thank", "thx", "cheers", "hey", "hi", "hello", "robot"})
# what a speaker says to take a word back: the word of the same sort said next replaces it
CORRECTIONS = (("no", "wait"), ("wait", "no"), ("sorry",), ("no",), ("wait",), ("actually",),
               ("i", "mean"), ("rather",), ("oops",), ("correction",), ("scratch", "that"),
               ("my", "bad"), ("or", "rather"))

# The words the reader looks for, the only ones a typing mistake is corrected into.
LEXICON = frozenset("""
left right turn turning turns take make hang go head bear veer swing walk continue keep
follow proceed straight ahead through across cross crossing opposite facing until till end
last next pass past passing after before beyond between corner door doors doorway room rooms
office offices entrance enter entering into exit leave leaving out outside corridor
corridors hallway hallways hall halls passage intersection junction lobby first second third
fourth fifth sixth seventh eighth ninth tenth another immediately immediate side sides
kitchen bathroom restroom toilet toilets lab laboratory number towards toward around
opening along down reach arrive destination goal until then once when there where please
""".split())
# Real words one edit away from a word of the lexicon, never "corrected" into it.
PROTECTED = frozenset("""
lift lifts light lights tight night might sight fight eight weight height lest lost list
loft felt let lets rest best west test ten then than them they the there their here hear
hare hole whole wall walls call ball tall half hale hell hill fill will well door dorm
floor flour four for fur far car bar room roam rome boom doom zoom moon roof rook rock
take tale talk make male mark more move love live give hang sang ring rang king kind bang
head bead read lead dead deal heal heat hear bear beer dear near gear fear pear year wear
turn burn tern torn tone town down dawn gown lawn dome done gone lone none one once ones
ends end and add odd old cold hold bold told sold fold gold mold
cross gross crass pass mass lass past pest vest nest pasta paste
next text sext nest
exit exits edit
last lust vast cast fast mast list least east
side sire site wide ride hide tide bide aide sided aids
after alter
entry entree enter inter
into onto unto
opening
lab lap lad lag tab cab jab dab lot lit lid
hall halls shall
office offices
""".split())


@dataclass(frozen=True)
class Word:
    """One word as the reader sees it, and the token of the instruction it came from."""
    text: str
    at: int                   # index of the token it came from
    corrected: bool = False   # a typing mistake was corrected into it


def _edits1(a: str, b: str) -> bool:
    """Whether ``a`` becomes ``b`` by one edit: a letter changed, dropped or added, or two
    neighbouring letters swapped."""
    if a == b:
        return False
    la, lb = len(a), len(b)
    if abs(la - lb) > 1:
        return False
    if la == lb:
        diff = [i for i in range(la) if a[i] != b[i]]
        if len(diff) == 1:
            return True
        return (len(diff) == 2 and diff[1] == diff[0] + 1
                and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    if la > lb:
        a, b = b, a
    # b is a with one letter added
    for i in range(len(b)):
        if b[:i] + b[i + 1:] == a:
            return True
    return False


_BY_LENGTH: dict[int, list[str]] = {}
for _w in LEXICON:
    _BY_LENGTH.setdefault(len(_w), []).append(_w)

COMMON_WORDS = 3000   # GloVe's most frequent words: real words, never a typing mistake


@functools.lru_cache(maxsize=1)
def common_words() -> frozenset[str]:
    """The most frequent words of English (GloVe 6B's first COMMON_WORDS, in the order of its
    counts): "all the way" is no "hall", "the west wing" no "swing", "center" no "enter"; the
    hand list PROTECTED covers rarer ones. Empty where the vectors are not installed."""
    try:
        from ..data.glove import most_frequent_words   # here: read only once words need it
        return frozenset(most_frequent_words(COMMON_WORDS))
    except NavplanError:
        return frozenset()


@functools.lru_cache(maxsize=64)
def _by_length(targets: frozenset[str]) -> dict[int, list[str]]:
    """A map's own words by length, made once per map (a reader keeps one frozenset)."""
    out: dict[int, list[str]] = {}
    for t in targets:
        out.setdefault(len(t), []).append(t)
    return out


def correct(token: str, protected: frozenset[str] = frozenset(),
            targets: frozenset[str] = frozenset()) -> str | None:
    """The word a misspelt ``token`` stands for, or None: one edit away from exactly one word
    of the lexicon or of ``targets`` (the map's own words of four letters or more: "the notice
    baord"), the token itself no word of the lexicon, of PROTECTED or of ``protected`` (the
    map's own names: "the Turing room" is no "turning"), at least 3 letters (a letter
    changed: at least 4). A common English word is only read as its stem ("takes", "turned")."""
    if (len(token) < 3 or not token.isalpha() or token in LEXICON or token in PROTECTED
            or token in protected or token in NUMBER_WORDS or token in ORDINALS
            or token in FILLERS):
        return None
    by_length = _by_length(targets)
    hits = set(_lexicon_hits(token)).union(*(_hits(token, by_length.get(n, ()))
                                             for n in (len(token) - 1, len(token), len(token) + 1)))
    return hits.pop() if len(hits) == 1 else None


@functools.lru_cache(maxsize=8192)
def _lexicon_hits(token: str) -> tuple[str, ...]:
    """:func:`_hits` in the lexicon: the same for every map, so kept per token (a reader met
    each token's ~160 comparisons again in every instruction)."""
    return tuple(w for n in (len(token) - 1, len(token), len(token) + 1)
                 for w in _hits(token, _BY_LENGTH.get(n, ())))


def _hits(token: str, words) -> list[str]:
    """The ``words`` that ``token`` may be a typing mistake for (see :func:`correct`)."""
    common = token in common_words()
    out = []
    for w in words:
        if _edits1(token, w):
            if len(w) == len(token) and len(token) < 4 and sorted(w) != sorted(token):
                continue     # a changed letter in a 3-letter word is too often a word
            if common and token[:-1] != w:
                continue
            out.append(w)
    return out


def number_at(words: list[str], i: int) -> tuple[int, int] | None:
    """(value, end) of a number said in words from ``words[i]``: ``twelve`` 12, ``twenty
    two`` 22, ``three twelve`` 312, ``two oh four`` 204, ``four hundred and six`` 406; a
    run of digits as said ("one oh six") is read digit by digit. None where none starts."""
    j = i
    parts: list[int] = []
    while j < len(words) and words[j] in NUMBER_WORDS:
        w = words[j]
        if w == "hundred":
            if not parts or parts[-1] >= 10 or len(parts) > 1:
                break
            base = parts.pop() * 100
            j += 1
            if j + 1 < len(words) and words[j] == "and" and words[j + 1] in NUMBER_WORDS:
                j += 1
            rest = number_at(words, j) if j < len(words) and words[j] != "hundred" else None
            if rest and rest[0] < 100:
                return base + rest[0], rest[1]
            return base, j
        v = NUMBER_WORDS[w]
        if w in TENS and j + 1 < len(words) and words[j + 1] in UNITS \
                and words[j + 1] not in ("zero", "oh"):
            v += UNITS[words[j + 1]]
            j += 1
        parts.append(v)
        j += 1
        if len(parts) == 3:
            break
    if not parts:
        return None
    if len(parts) == 1:
        return parts[0], j
    return int("".join(str(p) for p in parts)), j


def regularize(instruction: str, protected: frozenset[str] = frozenset(),
               targets: frozenset[str] = frozenset()) -> tuple[list[Word], list[str]]:
    """The instruction's words made regular (see the module's docstring), and notes of what
    was changed (a correction taken back, a word corrected). ``protected``: words never
    corrected (the map's names and landmarks); ``targets``: words a typing mistake may stand
    for besides the lexicon's (the map's own)."""
    tokens = tokenize(instruction)
    words: list[Word] = []
    notes: list[str] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.startswith("#"):
            # "#" is how the reader marks an ordinal (#3): one typed ("room #3") says nothing
            i += 1
            continue
        if t in ("don", "doesn", "didn") and tokens[i + 1:i + 3] == ["'", "t"]:
            # the tokenizer splits "don't" into don, ', t: one negation, before "don" is
            # corrected to "down"
            words.append(Word("dont", i))
            i += 3
            continue
        # 3rd, 10th: the tokenizer splits digits from letters
        if t.isdigit() and i + 1 < len(tokens) and tokens[i + 1] in ORDINAL_SUFFIXES:
            words.append(Word(f"#{int(t)}", i))
            i += 2
            continue
        if t in ORDINALS:
            words.append(Word(f"#{ORDINALS[t]}", i))
            i += 1
            continue
        if t == "hand" and words and words[-1].text in ("left", "right"):
            i += 1                                      # "left hand (side)"
            continue
        fixed = correct(t, protected, targets)
        if fixed is not None:
            notes.append(f"read {t!r} as {fixed!r}")
            if fixed in ORDINALS:
                words.append(Word(f"#{ORDINALS[fixed]}", i, True))
            else:
                words.append(Word(fixed, i, True))
            i += 1
            continue
        words.append(Word(t, i))
        i += 1
    words = _drop_fillers(words)
    words, taken_back = _take_back(words)
    notes += taken_back
    return words, notes


def _drop_fillers(words: list[Word]) -> list[Word]:
    out: list[Word] = []
    for k, w in enumerate(words):
        if w.text in FILLERS:
            # "like" and "so" are words too: "looks like", "so that"; as fillers they stand
            # between words of the route, so drop them only there
            if w.text == "like" and out and out[-1].text in ("looks", "look", "something"):
                out.append(w)
                continue
            continue
        if w.text == "right" and _discourse_right(words, k, out):
            continue
        if w.text == "you" and k + 1 < len(words) and words[k + 1].text == "know":
            continue
        if w.text == "know" and out and k > 0 and words[k - 1].text == "you":
            continue
        out.append(w)
    return out


def _discourse_right(words: list[Word], k: int, said: list[Word]) -> bool:
    """Whether "right" at ``words[k]`` only opens or tags what a speaker says, or stresses
    where a place is, naming no side: "right, so, from 702 you ...", "right so you ...",
    "you're in 402, right, the one ...", "it is right across from 2"."""
    nxt = [w.text for w in words[k + 1:k + 3] if w.text != ","]
    if not any(w.text not in ",." for w in said) and nxt[:1] == ["so"]:
        return True
    if k + 1 < len(words) and words[k + 1].text in ("across", "opposite", "beside", "behind") \
            and not (said and said[-1].text in ("turn", "go", "head", "bear", "keep", "take",
                                                 "make", "hang", "veer", "then", "and")):
        return True         # "it is right across from 2": directly, not a side
    before = [w.text for w in said[-6:]]
    return (before[-1:] == [","] and k + 1 < len(words) and words[k + 1].text == ","
            and "in" in before and ("re" in before or "are" in before))


def kind_of_word(text: str) -> str | None:
    """The sort of word a correction replaces: a side, an ordinal, a number."""
    if text in ("left", "right", "l", "r", "straight"):
        return "side"
    if text.startswith("#"):
        return "ordinal"
    if text.isdigit() or text in NUMBER_WORDS:
        return "number"
    return None


_SENTENCE_ENDS = frozenset(".!?;")


def _ellipsis(texts: list[str], j: int) -> bool:
    """Whether the stop at ``texts[j]`` is part of "..." (a speaker trailing off, not a
    sentence's end: "turn left... actually no, right")."""
    return texts[j] == "." and any(0 <= k < len(texts) and texts[k] == "."
                                   for k in (j - 1, j + 1))


def _take_back(words: list[Word]) -> tuple[list[Word], list[str]]:
    """``left, no sorry, right`` -> ``right``; ``the third wait the fourth door`` -> ``the
    fourth door``. A marker counts only where a word of one sort (a side, an ordinal, a
    number) stands shortly before it and a word of the same sort shortly after it."""
    texts = [w.text for w in words]
    drop: set[int] = set()
    notes = []
    i = 0
    while i < len(words):
        marker = next((m for m in CORRECTIONS if tuple(texts[i:i + len(m)]) == m), None)
        if marker is None:
            i += 1
            continue
        after = i + len(marker)
        while after < len(words):      # "no, sorry, I mean": one marker
            more = next((m for m in CORRECTIONS if tuple(texts[after:after + len(m)]) == m),
                        None)
            if more is not None:
                after += len(more)
            elif texts[after] in (",", "-", "."):
                after += 1
            else:
                break
        # "the one straight ahead": "the one" is a pronoun, not a number
        nxt = next((j for j in range(after, min(after + 3, len(words)))
                    if kind_of_word(texts[j]) and not (
                        texts[j] == "one" and j > 0 and texts[j - 1] in ("the", "that"))),
                   None)
        sort = kind_of_word(texts[nxt]) if nxt is not None else None
        before = None
        for j in range(i - 1, max(i - 9, -1), -1):
            if texts[j] in _SENTENCE_ENDS and not _ellipsis(texts, j):
                break                  # "Turn right. There is no door on the left."
            if sort and kind_of_word(texts[j]) == sort and j not in drop:
                before = j
                break
        if before is None or nxt is None:   # (a word before has the kind of the word at nxt)
            i += 1
            continue
        notes.append(f"took {texts[before]!r} back for {texts[nxt]!r}")
        # the new word takes the old one's place, so what was said around the old one still
        # holds ("past two doors on the left, no, three doors" -> "past three doors on the
        # left"); the marker, the new word and a repeat of the old word's noun go
        words[before] = Word(words[nxt].text, words[before].at, True)
        texts[before] = texts[nxt]
        gone = set(range(i, nxt + 1))
        if nxt + 1 < len(words) and before + 1 < len(words) and \
                texts[nxt + 1] == texts[before + 1] and texts[nxt + 1] not in _SENTENCE_ENDS:
            gone.add(nxt + 1)
        # the pause between the old word and the marker ("the second... sorry, the third")
        gone.update(x for x in range(before + 1, i) if texts[x] in (",", "-", "."))
        drop.update(gone)
        i = max(gone) + 1
    return [w for k, w in enumerate(words) if k not in drop], notes
