"""Rule-based decomposition of a motif description into a :class:`HierarchyNode` tree.

Covers the phrasings of SceneMotifCoder's descriptions and the paper's
examples, compositionally: single-type patterns ("a stack of five books",
"a horizontal row of three wall hooks", "a 2x3 grid of paintings on a wall",
"a letter H made of plates"), binary relations between two phrases ("X on top
of Y", "X left of Y", "X in front of Y", "X next to Y", "X facing Y",
"N X around a round Y", "X and Y on each side of Z") where each side may be
itself a phrase, and attachments ("Y with N X around it", "P with a glass in
front", "a bed with nightstands on each side"). Anything else raises
:class:`hsm.errors.InputError` with a one-line reason.
"""

from __future__ import annotations

import math
import re

from .. import categories as cats
from .. import knowledge
from .. import relations as rels
from ..errors import InputError
from ..relations import Rel
from .hierarchy import HierarchyNode


def numbers() -> dict[str, int]:
    """Number words of the knowledge base's lexicon, with "a pair of" and "a few" as counts."""
    lex = knowledge.current().lexicon
    out = dict(lex.number_words)
    out.update({"pair of": 2, "a pair of": 2, "a few": lex.collectives.get("few", 3)})
    return out


def _num() -> str:
    """A regex alternative of a number: digits or a number word."""
    words = sorted((k for k in numbers() if " " not in k), key=len, reverse=True)
    return r"(?:\d+|a pair of|pair of|a few|" + "|".join(map(re.escape, words)) + r")"


_SHAPES = {"round", "circular", "rectangular", "rectangle", "square", "oval", "large", "small", "big", "little",
           "tall", "short", "long"}


def _seat(name: str) -> bool:
    kb = knowledge.current()
    return name in kb and kb.has_role(name, "seat")


def _table(name: str) -> bool:
    kb = knowledge.current()
    return name in kb and kb.has_role(name, "table_like")


FONT = {  # 5 rows x 3 columns, "#" = object
    "A": [".#.", "#.#", "###", "#.#", "#.#"], "B": ["##.", "#.#", "##.", "#.#", "##."],
    "C": [".##", "#..", "#..", "#..", ".##"], "D": ["##.", "#.#", "#.#", "#.#", "##."],
    "E": ["###", "#..", "##.", "#..", "###"], "F": ["###", "#..", "##.", "#..", "#.."],
    "G": [".##", "#..", "#.#", "#.#", ".##"], "H": ["#.#", "#.#", "###", "#.#", "#.#"],
    "I": ["###", ".#.", ".#.", ".#.", "###"], "J": ["..#", "..#", "..#", "#.#", ".#."],
    "K": ["#.#", "#.#", "##.", "#.#", "#.#"], "L": ["#..", "#..", "#..", "#..", "###"],
    "M": ["#.#", "###", "###", "#.#", "#.#"], "N": ["#.#", "###", "###", "###", "#.#"],
    "O": [".#.", "#.#", "#.#", "#.#", ".#."], "P": ["##.", "#.#", "##.", "#..", "#.."],
    "Q": [".#.", "#.#", "#.#", "##.", ".##"], "R": ["##.", "#.#", "##.", "#.#", "#.#"],
    "S": [".##", "#..", ".#.", "..#", "##."], "T": ["###", ".#.", ".#.", ".#.", ".#."],
    "U": ["#.#", "#.#", "#.#", "#.#", "###"], "V": ["#.#", "#.#", "#.#", "#.#", ".#."],
    "W": ["#.#", "#.#", "###", "###", "#.#"], "X": ["#.#", "#.#", ".#.", "#.#", "#.#"],
    "Y": ["#.#", "#.#", ".#.", ".#.", ".#."], "Z": ["###", "..#", ".#.", "#..", "###"],
}


def parse_description(text: str) -> HierarchyNode:
    """The motif hierarchy of a description such as "a stack of five books" (see module doc)."""
    if not isinstance(text, str) or not text.strip():
        raise InputError("the motif description is empty")
    if len(text) > 500:
        raise InputError(f"the motif description is too long ({len(text)} characters, at most 500)")
    odd = re.search(r"[^a-zA-Z0-9 ,.;:!'\-\s]", text)
    if odd or ";" in text:
        ch = odd.group(0) if odd else ";"
        raise InputError(f"unexpected character {ch!r} in the motif description; use plain words such as "
                         f"'a stack of five books'")
    t = _clean(text)
    node = _phrase(t, wall=_is_wall_text(t))
    if node.type == "object":
        if (node.amount or 1) == 1:
            raise InputError(f"no arrangement in {text.strip()!r}: describe how objects are arranged "
                             f"(e.g. 'a stack of five books', 'a lamp left of a vase')")
        node = HierarchyNode(type="row", description=t, elements=[node])
    node.description = text.strip()
    return node


def _clean(text: str) -> str:
    t = text.lower().strip().rstrip(".!")
    t = re.sub(r"[,;]", " ", t)
    t = re.sub(r"\s+", " ", t)
    t = re.sub(r"\b(evenly spaced|neatly|placed|arranged|positioned|standing|set)\b", " ", t)
    return re.sub(r"\s+", " ", t).strip()


def _is_wall_text(t: str) -> bool:
    return bool(re.search(r"\b(on|along|against) (a|the) wall\b|\bwall[- ]mounted\b|\bhanging\b", t))


def _strip_wall(t: str) -> str:
    return re.sub(r"\s*\b(on|along|against) (a|the) wall\b", "", t).strip()


# --- phrases -----------------------------------------------------------------------------

def _alts(phrases) -> str:
    """One regex alternation of literal phrases, longest first."""
    return "|".join(re.escape(p) for p in sorted(set(phrases), key=lambda x: (-len(x), x)))


_TAKES_OBJECT = (Rel.ON_EACH_SIDE, Rel.SURROUND, Rel.IN_FRONT_OF, Rel.BEHIND, Rel.ON_TOP, Rel.LEFT_OF, Rel.RIGHT_OF,
                 Rel.NEXT_TO)
"""Relations an attachment ("... with a lamp on the left") can name, in the order they are tried."""
def _attach_pattern(r: Rel) -> str:
    """The phrases of ``r`` whose reference is implied: bare ones, and the others followed by it/them."""
    named = tuple(f"{p} {w}" for p in rels.phrases(r) if p != "on" for w in ("it", "them"))
    return f"(?:{_alts(rels.phrases(r, bare=True) + named)})"


_ATTACH = [(_attach_pattern(r), r) for r in _TAKES_OBJECT] + [(_attach_pattern(Rel.NEAR), Rel.NEXT_TO)]
_ATTACH_OF = [(_alts(p for p in rels.phrases(r) if p != "on"), r) for r in _TAKES_OBJECT]
_BINARY = [(f" (?:{_alts(p for p in rels.phrases(r) if p != 'on')}) ", r)
           for r in (Rel.ON_EACH_SIDE, Rel.SURROUND, Rel.ON_TOP, Rel.LEFT_OF, Rel.RIGHT_OF, Rel.IN_FRONT_OF,
                     Rel.BEHIND, Rel.NEXT_TO, Rel.FACE_TO)] + [(" on ", Rel.ON_TOP)]
"""``X <phrase> Y`` patterns in the order they are tried ("on" last: "on top of", "on the left of" first)."""


def _phrase(t: str, wall: bool) -> HierarchyNode:
    t = _strip_wall(t.strip())
    # attachments: "HEAD with TAIL REL"
    for m in reversed(list(re.finditer(r" with ", t))):
        head, tail = t[:m.start()], t[m.end():]
        for pat, rel in _ATTACH_OF:  # "... with two side tables on each side of the sofa": attach to that object
            mm = re.fullmatch(rf"(.+?) (?:{pat}) (?:the|it|them|a|an) (.+)", tail)
            if mm and mm.group(2) not in ("it", "them"):
                head_node = _phrase(head, wall)
                target = _objects(mm.group(2)).description
                if _replace_object(head_node, target, lambda ref, _r=rel, _o=mm.group(1): _relate(
                        _r, ref, _phrase(_o, wall), tail)):
                    head_node.description = t
                    return head_node
        parts = _attachments(tail)
        if parts:
            node = _phrase(head, wall)
            for rel, what in parts:  # "with a lamp on the left and a chair in front": nest in order
                sides = re.split(r" and ", what) if rel == Rel.ON_EACH_SIDE else [what]
                other = _phrase(what, wall) if len(sides) == 1 else [_objects(x) for x in sides]
                node = _relate(rel, node, other, t)
            return node
    for pat, rel in _BINARY:
        m = re.search(pat, t)
        if m and m.start() > 0:
            left, right = t[:m.start()], t[m.end():]
            return _binary(rel, left, right, t, wall)
    single = _single(t, wall)
    if single is not None:
        return single
    return _objects(t)


def _attachments(tail: str) -> list[tuple[str, str]] | None:
    """``[(relation, phrase), ...]`` when ``tail`` is one or more ``and``-joined parts each ending in a relation."""
    split = re.split(r" and (?=(?:a|an|the|one|two|three|four|five|six|\d+) )", tail)
    for pieces in ([split] if len(split) > 1 else []) + [[tail]]:
        out = []
        for piece in pieces:
            rel = next(((r, mm.group(1)) for pat, r in _ATTACH if (mm := re.fullmatch(rf"(.+?) (?:{pat})", piece))),
                       None)
            if rel is None:
                break
            out.append(rel)
        else:
            return out
    return None


def _replace_object(node: HierarchyNode, label: str, make) -> bool:
    """Replace the first object element labelled ``label`` in ``node``'s tree by ``make(element)``."""
    for k, e in enumerate(node.elements):
        if e.type == "object" and e.description == label:
            node.elements[k] = make(e)
            return True
        if e.type != "object" and _replace_object(e, label, make):
            return True
    return False


def _binary(rel: Rel, left: str, right: str, t: str, wall: bool) -> HierarchyNode:
    if rel == Rel.ON_EACH_SIDE:
        parts = re.split(r" and ", left)
        center = _phrase(right, wall)
        sides = [_objects(p) for p in parts]
        return _relate(Rel.ON_EACH_SIDE, center, sides[0] if len(sides) == 1 else sides, t)
    a, b = _phrase(left, wall), _phrase(right, wall)
    return _relate(rel, b, a, t)


def _relate(rel: Rel, ref: HierarchyNode, other, t: str) -> HierarchyNode:
    """Motif for ``other`` placed by relation ``rel`` relative to ``ref`` (the primary)."""
    if isinstance(other, list):
        if len(other) > 2:
            raise InputError(f"on_each_side takes at most two side objects, got {len(other)} in {t!r}")
        return HierarchyNode(type="on_each_side", description=t, elements=[ref, *other])
    if rel == Rel.SURROUND:
        cat = _category(ref)
        rect = cat is not None and (cat.name in ("dining_table", "rug", "bed", "coffee_table", "desk", "counter",
                                                 "pool_table", "ping_pong_table", "kitchen_island"))
        shape = ref.params.pop("_shape", None) if ref.type == "object" else None
        if shape in ("rectangular", "rectangle", "square", "oval"):
            rect = True
        elif shape in ("round", "circular"):
            rect = False
        if other.type == "object" and other.params.pop("_plural", False):
            other = other.model_copy(update={"amount": 4})
        return HierarchyNode(type="rectangular_perimeter" if rect else "surround", description=t,
                             elements=[_obj_only(ref), other])
    if rel == Rel.ON_EACH_SIDE:
        cat = _category(ref)
        if cat is not None and cat.name in ("bed", "bunk_bed") and other.type == "object":
            return HierarchyNode(type="bed_setup", description=t, elements=[ref, other])
        if other.type == "object" and (other.amount or 1) > 2:
            raise InputError(f"'on each side' places one or two objects, got {other.amount} in {t!r}")
        return HierarchyNode(type="on_each_side", description=t, elements=[ref, _one(other)])
    if rel == Rel.ON_TOP:
        return HierarchyNode(type="on_top", description=t, elements=[ref, other])
    if rel == Rel.LEFT_OF:  # other on ref's left
        return HierarchyNode(type="left_of", description=t, elements=[ref, other])
    if rel == Rel.RIGHT_OF:  # other on ref's right: ref on other's left (both face the same way)
        return HierarchyNode(type="left_of", description=t, elements=[other, ref])
    if rel == Rel.BEHIND:
        return HierarchyNode(type="in_front_of", description=t, elements=[other, ref])
    if rel == Rel.FACE_TO:
        return HierarchyNode(type="face_to_face", description=t, elements=[ref, other])
    if rel == Rel.IN_FRONT_OF:
        rc, oc = _category(_first_object(ref)), _category(other)
        if rc is not None and oc is not None and _table(rc.name) and _seat(oc.name):
            return HierarchyNode(type="face_to_face", description=t, elements=[ref, other])
        return HierarchyNode(type="in_front_of", description=t, elements=[ref, other])
    return HierarchyNode(type="next_to", description=t, elements=[ref, other])


def _first_object(n: HierarchyNode) -> HierarchyNode:
    """The primary object of a subtree (following the first element down)."""
    while n.type != "object" and n.elements:
        n = n.elements[0]
    return n


def _one(n: HierarchyNode) -> HierarchyNode:
    return n.model_copy(update={"amount": 1}) if n.type == "object" else n


def _obj_only(n: HierarchyNode) -> HierarchyNode:
    if n.type == "object":
        n.params.pop("_shape", None)
    return n


def _category(n: HierarchyNode):
    return cats.lookup(n.description)[0] if n.type == "object" else None


_SINGLE = re.compile(
    rf"^(?:a |an )?(?:(?P<orient>horizontal|vertical) )?(?:(?P<r>\d+) ?x ?(?P<c>\d+) )?"
    rf"(?:(?P<shape>rectangle|rectangular|square) )?(?P<kind>stack|pile|row|line|column|pyramid|grid)"
    rf" of (?:(?P<n>{_num()}) )?(?P<what>.+)$")


def _single(t: str, wall: bool) -> HierarchyNode | None:
    m = re.fullmatch(r"(?:a |an |the )?letter (?P<ch>[a-z]) (?:made of|made out of|formed by|of) (?P<what>.+)", t)
    if m:
        obj = _objects(m.group("what"))
        mask = FONT[m.group("ch").upper()]
        n = sum(r.count("#") for r in mask)
        return HierarchyNode(type="grid", description=t, elements=[obj.model_copy(update={"amount": n})],
                             params={"rows": len(mask), "cols": len(mask[0]), "mask": mask})
    m = re.fullmatch(rf"(?P<n>{_num()}) (?P<what>.+?) (?P<kind>stacked(?: up)?(?: on top of each other)?|"
                     rf"in a (?:horizontal |vertical )?(?:row|line|column|pile|stack|grid)|piled(?: up)?|"
                     rf"vertically aligned|side by side)", t)
    if m:
        k = m.group("kind")
        kind = ("stack" if "stack" in k else "pile" if "pile" in k else "grid" if "grid" in k else
                "column" if ("column" in k or "vertical" in k) else "row")
        return _make_single(kind, "vertical" if "vertical" in k else None, None, m.group("n"), m.group("what"), t, wall)
    m = _SINGLE.match(_strip_wall(t))
    if not m:
        return None
    rc = (int(m.group("r")), int(m.group("c"))) if m.group("r") else None
    return _make_single(m.group("kind"), m.group("orient"), rc, m.group("n"), m.group("what"), t, wall)


def _make_single(kind: str, orient: str | None, rc, n: str | None, what: str, t: str, wall: bool) -> HierarchyNode:
    obj = _objects(_strip_wall(what) if n is None else f"{n} {_strip_wall(what)}")
    count = obj.amount or 1
    if rc is not None:
        count = rc[0] * rc[1]
    cat = _category(obj)
    walled = wall or (cat is not None and cat.kind == "wall") or "wall" in obj.description
    one = obj.model_copy(update={"amount": count})
    if kind == "stack":
        return HierarchyNode(type="stack", description=t, elements=[one])
    if kind == "pile":
        return HierarchyNode(type="pile", description=t, elements=[one])
    if kind == "pyramid":
        return HierarchyNode(type="pyramid", description=t, elements=[one])
    if kind == "grid":
        r, c = rc if rc else _factor(count)
        typ = "wall_grid" if (orient == "vertical" or walled) else "grid"
        return HierarchyNode(type=typ, description=t, elements=[one],
                             params={"rows": r, "cols": c})
    if kind == "column" or orient == "vertical":
        return HierarchyNode(type="wall_vertical_column" if walled or orient == "vertical" else "stack",
                             description=t, elements=[one])
    return HierarchyNode(type="wall_horizontal_row" if walled else "row", description=t, elements=[one])


def _factor(n: int) -> tuple[int, int]:
    """Rows x columns closest to square with rows * cols == n (rows <= cols)."""
    r = int(math.isqrt(n))
    while n % r:
        r -= 1
    return r, n // r


def _objects(t: str) -> HierarchyNode:
    """One object phrase: optional count word, adjectives, a (plural) noun."""
    t = _strip_wall(t.strip())
    t = re.sub(r"^(?:the|some of the)\s+", "", t)
    m = re.match(rf"^({_num()})\s+(.+)$", t)
    amount, rest = 1, t
    plural = False
    if m:
        word = m.group(1)
        amount = int(word) if word.isdigit() else numbers()[word]
        rest = m.group(2)
    rest = re.sub(r"\b(of|made of)\b.*$", "", rest).strip() if not re.search(r"\bcup of\b", rest) else rest
    words = [w for w in re.split(r"\s+", rest) if w]
    shape = next((w for w in words if w in _SHAPES), None)
    words = [w for w in words if w not in _SHAPES] or words
    if not words or not all(re.fullmatch(r"[a-z][a-z'\-]*", w) for w in words):
        raise InputError(f"cannot read an object name in {t!r}")
    stop = {"it", "them", "and", "or", "with", "the", "of", "to", "on", "in", "at", "is", "are", "a", "an", "by",
            "from", "each", "around", "behind", "next", "beside", "facing", "surrounding"}
    bad = [w for w in words if w in stop]
    if bad:
        raise InputError(f"cannot read an object name in {t!r} (unexpected word {bad[0]!r}); describe the "
                         f"arrangement like 'four chairs around a round table'")
    if len(words) > 4:
        raise InputError(f"cannot understand {t!r}: expected an object such as 'a book' or 'three chairs'")
    if not m and cats.singular(words[-1]) != words[-1] and not words[-1].endswith("ss"):
        amount, plural = 2, True
    words[-1] = cats.singular(words[-1])
    if words[-1] == "wineglass":
        words[-1:] = ["wine", "glass"]
    if amount < 1 or amount > 50:
        raise InputError(f"count {amount} in {t!r} is out of range (1..50)")
    params = {"_shape": shape} if shape else {}
    if plural:
        params["_plural"] = True
    return HierarchyNode(type="object", description=" ".join(words), amount=amount, params=params)
