"""The knowledge base: object types, room types and the lexicon, with the indexes every module uses.

A :class:`KnowledgeBase` is immutable once built. :mod:`hsm.knowledge.load` builds it from the
package's YAML files and any user folders merged over them (``--knowledge DIR``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from ..errors import InputError
from .models import BuildingRules, Group, GroupMember, Lexicon, ObjectType, RoomType
from .words import normalize, phrase_plural, phrase_singular, singular

_Object = ObjectType


class KnowledgeError(InputError):
    """The knowledge base files are invalid (a bad record, a dangling reference)."""


def room_search_text(text: str) -> str:
    """``text`` normalised to single-spaced words of letters, digits and apostrophes, with a space at each end
    (room names are searched in it as ``" name "``)."""
    return re.sub(r" +", " ", " " + re.sub(r"[^a-z0-9' ]+", " ", normalize(text)) + " ")


@dataclass(frozen=True, eq=False)
class KnowledgeBase:
    """Object types, room types and lexicon (compared and hashed by identity)."""

    objects: dict[str, _Object]
    rooms: dict[str, RoomType]
    lexicon: Lexicon
    groups: dict[str, Group] = field(default_factory=dict)
    """Functional groups by name (``groups.yaml``)."""
    sources: tuple[str, ...] = field(default=())
    """The folders it was loaded from, built-in first."""
    buildings: BuildingRules = field(default_factory=lambda: BuildingRules.model_validate({}))
    """Room rules, adjacency and building kinds of multi-room buildings (``buildings.yaml``)."""

    # --- checks -------------------------------------------------------------------------------

    def check(self) -> None:
        """Raise :class:`KnowledgeError` on dangling references or unknown roles."""
        roles = {r.name for r in self.lexicon.roles}
        problems: list[str] = []
        for o in self.objects.values():
            if o.parent is not None and o.parent not in self.objects:
                problems.append(f"object {o.name}: unknown parent {o.parent!r}")
            if o.prefer is not None and (o.prefer not in self.objects or self.objects[o.prefer].prefer):
                problems.append(f"object {o.name}: prefer names {o.prefer!r}, which is unknown or generic itself")
            for c in o.companions:
                if c.category not in self.objects:
                    problems.append(f"object {o.name}: unknown companion {c.category!r}")
            for r in o.roles:
                if roles and r not in roles:
                    problems.append(f"object {o.name}: unknown role {r!r}")
            for s in o.surfaces:
                key = s.removeprefix("role:")
                if (s.startswith("role:") and roles and key not in roles) or (
                    not s.startswith("role:") and s not in self.objects
                ):
                    problems.append(f"object {o.name}: unknown surface {s!r}")
        for role in self.lexicon.role_densities:
            if roles and role not in roles:
                problems.append(f"lexicon: role_densities names unknown role {role!r}")
        for rt in self.rooms.values():
            for generic, specific in rt.prefer.items():
                if generic not in self.objects or specific not in self.objects:
                    problems.append(f"room {rt.name}: prefer {generic!r} -> {specific!r} names an unknown object")
            for ro in (*rt.essential, *rt.optional):
                if ro.category not in self.objects:
                    problems.append(f"room {rt.name}: unknown object {ro.category!r}")
                for a in ro.alternatives:
                    if a not in self.objects:
                        problems.append(f"room {rt.name}: {ro.category} names an unknown alternative {a!r}")
            for t in rt.templates:
                for cat in t.objects:
                    if cat not in self.objects:
                        problems.append(f"room {rt.name}: template {t.arrangement} names unknown object {cat!r}")
        for g in self.groups.values():
            cats = {m.category for m in g.members}
            for name in (*g.anchor, *g.exact, *(c for m in g.members for c in (m.category, *m.also))):
                if name not in self.objects:
                    problems.append(f"group {g.name}: unknown object {name!r}")
            for m in g.members:
                if m.ref is not None and m.ref not in cats:
                    problems.append(f"group {g.name}: {m.category} is placed by {m.ref!r}, which is no member")
        for rt in self.rooms.values():
            for gname in rt.groups:
                if gname not in self.groups:
                    problems.append(f"room {rt.name}: unknown group {gname!r}")
        if self.lexicon.default_room_type not in self.rooms:
            problems.append(f"lexicon: default room type {self.lexicon.default_room_type!r} is not a room type")
        for noun, host in self.lexicon.container_hosts.items():
            if host not in self.objects:
                problems.append(f"lexicon: container_hosts: {noun!r} names unknown object {host!r}")
        for phrase, items in self.lexicon.contents.items():
            for item in items:
                parts = item.split()
                if (
                    not parts
                    or parts[-1] not in self.objects
                    or (len(parts) == 2 and not parts[0].isdigit())
                    or len(parts) > 2
                ):
                    problems.append(f"lexicon: contents of {phrase!r}: {item!r} is not '[count] object_type'")
        problems.extend(self._building_problems())
        seen: dict[str, str] = {}
        for o in self.objects.values():
            for alias in sorted(self._declared_names(o)):
                other = seen.setdefault(alias, o.name)
                if other != o.name:
                    problems.append(f"name {alias!r} is declared by both {other} and {o.name}")
        if problems:
            raise KnowledgeError(
                "invalid knowledge base: "
                + "; ".join(problems[:12])
                + (f" (and {len(problems) - 12} more)" if len(problems) > 12 else "")
            )

    def contents(self, phrase: str) -> list[tuple[int, str]] | None:
        """What a container phrase holds ("dj" for "a DJ setup"): ``(count, object type)`` pairs, else ``None``."""
        items = self.lexicon.contents.get(normalize(phrase))
        if items is None:
            return None
        out = []
        for item in items:
            parts = item.split()
            out.append((int(parts[0]) if len(parts) == 2 else 1, parts[-1]))
        return out

    def _building_problems(self) -> list[str]:
        """Room types ``buildings.yaml`` names that the knowledge base does not have."""
        b = self.buildings
        named = [(f"buildings rule {r.name}", n) for r in b.rooms for n in (r.name, *r.attach_to)]
        named += [(f"buildings adjacency {a.a}-{a.b}", n) for a in b.adjacency for n in (a.a, a.b)]
        named += [
            (f"building kind {k.name}", n)
            for k in b.kinds
            for n in (*k.default_rooms, *k.room_map.values(), *k.marker_rooms, k.corridor)
        ]
        return [f"{where}: unknown room type {n!r}" for where, n in named if n not in self.rooms]

    # --- object types ---------------------------------------------------------------------------

    def object(self, name: str) -> _Object:
        """The object type with this canonical name (``KeyError`` otherwise)."""
        return self.objects[name]

    def __contains__(self, name: str) -> bool:
        return name in self.objects

    def __iter__(self) -> Iterator[_Object]:
        return iter(self.objects.values())

    def head_type(self, name: str) -> str | None:
        """The object type a name stands for: itself when known, else the type its head noun names (the planner's
        own name for "a puzzle table", ``puzzle_table``, is a ``table``); ``None`` when even the head is unknown."""
        if name in self.objects:
            return name
        cache: dict[str, str | None] = self.__dict__.setdefault("_head_types", {})
        if name not in cache:
            phrase = name.replace("_", " ")
            cache[name] = self.lookup(phrase) or self.head_lookup(phrase)[0]
        return cache[name]

    def ancestors(self, name: str) -> list[str]:
        """``name`` and its parents, nearest first (for a name the knowledge base knows only by its head, the
        head's type and its parents: :meth:`head_type`)."""
        out: list[str] = []
        cur: str | None = self.head_type(name)
        while cur is not None and cur in self.objects and cur not in out:
            out.append(cur)
            cur = self.objects[cur].parent
        return out

    def is_a(self, name: str, ancestor: str) -> bool:
        return ancestor in self.ancestors(name)

    def same_kind(self, a: str, b: str) -> bool:
        """``a`` and ``b`` are the same type, or one is a kind of the other ("chair" and "office_chair")."""
        return a == b or (
            a in self.objects
            and b in self.objects
            and (self.is_a(a, b) or self.is_a(b, a))
            or b in self.objects
            and self.is_a(a, b)
            or a in self.objects
            and self.is_a(b, a)
        )

    def has_role(self, name: str, role: str) -> bool:
        """True when the object type, or one of its ancestors, has ``role``."""
        return any(role in self.objects[a].roles for a in self.ancestors(name))

    def stands_on(self, name: str, host: str) -> bool:
        """Whether the small object type ``name`` usually stands on furniture of type ``host``: the host, or one
        of its ancestors, is one of its ``surfaces``, or has a ``role:`` named there.

        >>> from hsm.knowledge import current
        >>> current().stands_on("cash_register", "checkout_counter"), current().stands_on("cash_register", "bed")
        (True, False)
        """
        if name not in self.objects or host not in self.objects:
            return False
        up = self.ancestors(host)
        for s in self.objects[name].surfaces:
            if s.startswith("role:") and self.has_role(host, s.removeprefix("role:")):
                return True
            if s in up:
                return True
        return False

    def anchors(self, group: Group, name: str) -> bool:
        """Whether an object of type ``name`` anchors ``group``: it is one of its anchors or a kind of one."""
        return name in self.objects and (name in group.exact or any(self.is_a(name, a) for a in group.anchor))

    def member_match(self, group: Group, name: str) -> tuple[GroupMember, int] | None:
        """The rule of ``group`` that places an object of type ``name`` (its category or a kind of it, or one of its
        ``also`` types itself) and how far up ``name``'s ancestors the match is (0: the type itself); ``None`` if
        none does."""
        if name not in self.objects:
            return None
        chain = self.ancestors(name)
        best: tuple[GroupMember, int] | None = None
        for m in group.members:
            # the rule's own category takes its kinds too; an ``also`` type only itself (a plain chair at a
            # table, not every kind of chair)
            for c in (m.category, *(a for a in m.also if a == name)):
                if c in chain and (best is None or chain.index(c) < best[1]):
                    best = (m, chain.index(c))
        return best

    def member_rule(self, group: Group, name: str) -> GroupMember | None:
        """The rule of ``group`` that places an object of type ``name``, or ``None``."""
        found = self.member_match(group, name)
        return found[0] if found else None

    def groups_with_member(self, name: str) -> list[Group]:
        """The groups an object of type ``name`` is a member of, the most specific match first (an armchair is
        a conversation seat before it is a dining chair), then in file order."""
        found = [(m[1], k, g) for k, g in enumerate(self.groups.values()) if (m := self.member_match(g, name))]
        return [g for _, _, g in sorted(found, key=lambda t: (t[0], t[1]))]

    def with_role(self, role: str) -> list[str]:
        return [o.name for o in self.objects.values() if self.has_role(o.name, role)]

    def inherited(self, name: str, attr: str) -> Any:
        """The first value of field ``attr`` that is not ``None`` on ``name`` or its ancestors, nearest first;
        ``None`` when none gives one (or ``name`` is unknown)."""
        for a in self.ancestors(name):
            v = getattr(self.objects[a], attr)
            if v is not None:
                return v
        return None

    def access_sides(self, name: str) -> tuple[str, ...]:
        """Sides of ``name`` that must stay reachable (``access_sides``, inherited); ``()`` for none."""
        return tuple(self.inherited(name, "access_sides") or ())

    def wall_height(self, name: str) -> float:
        """Preferred centre height (m) of ``name`` on a wall (``wall_height``, inherited, else the lexicon's)."""
        v = self.inherited(name, "wall_height")
        return float(v) if v is not None else self.lexicon.wall_height

    def outline(self, name: str) -> str | None:
        """``rectangular``, ``round`` or ``None`` (unknown): the footprint of ``name`` when nothing is said."""
        v = self.inherited(name, "outline")
        return str(v) if v is not None else None

    def density(self, name: str) -> float:
        """Density prior (kg/m³) of ``name``: its own or an ancestor's ``density``, else that of its first role
        in the lexicon's ``role_densities``, else the lexicon's ``default_density``."""
        v = self.inherited(name, "density")
        if v is not None:
            return float(v)
        if name in self.objects:
            for role, rho in self.lexicon.role_densities.items():
                if self.has_role(name, role):
                    return float(rho)
        return self.lexicon.default_density

    @staticmethod
    def _declared_names(o: _Object) -> set[str]:
        return {normalize(o.name), *(normalize(s) for s in o.synonyms)}

    @staticmethod
    def _aliases_of(o: _Object) -> Iterable[str]:
        for n in (o.name.replace("_", " "), *o.synonyms):
            a = normalize(n)
            yield a
            yield normalize(phrase_plural(a))
        for p in o.plurals:
            yield normalize(p)

    @cached_property
    def aliases(self) -> dict[str, str]:
        """Every normalised name, synonym and plural -> canonical object name.

        Declared names win over derived plurals; earlier files win over later ones for a
        phrase two types both derive.
        """
        table: dict[str, str] = {}
        for o in self.objects.values():
            for a in self._declared_names(o):
                table.setdefault(a, o.name)
        for o in self.objects.values():
            for a in self._aliases_of(o):
                table.setdefault(a, o.name)
        return table

    @cached_property
    def max_alias_words(self) -> int:
        return max(len(a.split()) for a in self.aliases)

    def lookup(self, phrase: str) -> str | None:
        """The object type a noun phrase names exactly (name, synonym or plural), or ``None``.

        >>> from hsm.knowledge import current
        >>> current().lookup("Coffee Tables"), current().lookup("bookshelves")
        ('coffee_table', 'bookshelf')
        """
        name = self._lookup(phrase)
        if name is not None and self.objects[name].prefer:
            return self.objects[name].prefer
        return name

    def _lookup(self, phrase: str) -> str | None:
        t = normalize(phrase)
        table = self.aliases
        if t in table:
            return table[t]
        s = phrase_singular(t)
        if s in table:
            return table[s]
        words = t.split()
        if len(words) > 1:
            alls = " ".join(singular(w) for w in words)
            return table.get(alls)
        return None

    def compound_lookup(self, word: str) -> tuple[str | None, str]:
        """A closed compound whose last part is a known noun: ``"cookbooks"`` -> ``("book", "cook")``.

        The tail must be at least four letters and the first part at least three. The head noun
        decides, as in an open compound ("picture book" is a book). Returns ``(name, first part)``
        or ``(None, "")``.
        """
        w = singular(normalize(word))
        if " " in w or not w.isalpha():
            return None, ""
        for k in range(3, len(w) - 3):
            name = self.lookup(w[k:])
            if name is not None:
                return name, w[:k]
        return None, ""

    def head_lookup(self, phrase: str) -> tuple[str | None, str]:
        """The longest known tail of a noun phrase: ``("red coffee table")`` -> ``coffee_table``.

        Returns ``(name, matched tail)``; the head noun decides, modifiers before it do not
        ("cookbooks" is a book, "peripherals" is not a mouse). ``(None, "")`` when even the last
        word is unknown.
        """
        words = normalize(phrase).split()
        for k in range(len(words)):
            tail = " ".join(words[k:])
            name = self.lookup(tail)
            if name is not None:
                return name, tail
        return None, ""

    def contained_lookup(self, phrase: str) -> str | None:
        """The longest known name contained in ``phrase`` as whole words, anywhere in it.

        For labels of asset packs ("lounge sofa corner" -> ``sofa``); user text goes through
        :meth:`head_lookup`, where the head noun decides.
        """
        words = [singular(w) for w in normalize(phrase).split()]
        best: tuple[int, int, str] | None = None
        for n in range(min(len(words), self.max_alias_words), 0, -1):
            for i in range(len(words) - n + 1):
                name = self.lookup(" ".join(words[i : i + n]))
                if name is not None and (best is None or (n, i) > best[:2]):
                    best = (n, i, name)
            if best is not None:
                return best[2]
        return None

    # --- room types -----------------------------------------------------------------------------

    def room(self, name: str) -> RoomType:
        return self.rooms[name]

    @cached_property
    def room_aliases(self) -> dict[str, str]:
        table: dict[str, str] = {}
        for r in self.rooms.values():
            for n in (r.name, *r.synonyms):
                a = normalize(n)
                table.setdefault(a, r.name)
                table.setdefault(normalize(phrase_plural(a)), r.name)
        return table

    def find_room(self, text: str) -> tuple[str, int, int] | None:
        """The room type named earliest in ``text`` (longest name at that place).

        Returns ``(room type, start, end)`` as character offsets into ``room_search_text(text)[1:]``, or
        ``None``.
        """
        t = room_search_text(text)
        found: list[tuple[bool, int, int, str]] = []
        ambiguous = self.ambiguous_room_aliases
        for alias, name in self.room_aliases.items():
            # the pattern below needs exactly this; most aliases fail it (and compile no pattern)
            if f" {alias} " not in t:
                continue
            for mt in re.finditer(rf"(?<= ){re.escape(alias)}(?= )", t):
                if " " not in alias and self.in_object_name(t[1:].split(" "), t[: mt.start()].count(" ") - 1):
                    continue  # "a bar cart", "a salad bar": not a pub
                found.append((alias in ambiguous, mt.start(), -len(alias), name))
        if not found:
            return None
        best = min(found)
        # a room name right before another modifies it: "a basement home gym" is a gym, the head decides; but
        # a home's room in an institution is the institution's ("a kindergarten playroom" is a kindergarten's)
        while True:
            after = [c for c in found if c[1] == best[1] - best[2] + 1 and not c[0]]
            if not after:
                break
            head = min(after)
            if self.rooms[head[3]].domain == "home" and self.rooms[best[3]].domain != "home":
                break
            best = head
        return best[3], best[1] - 1, best[1] - 1 - best[2]

    @cached_property
    def ambiguous_room_aliases(self) -> frozenset[str]:
        """Room names that also name an object ("buffet": a room and a sideboard).

        Such a name is the text's room only when no other room name occurs in it.
        """
        return frozenset(a for a in self.room_aliases if self.lookup(a) is not None)

    @cached_property
    def object_names_with_room_words(self) -> dict[str, tuple[str, ...]]:
        """One-word room names and the object names they are a word of ("bar": "bar cart", "salad bar")."""
        room_words = {a for a in self.room_aliases if " " not in a}
        out: dict[str, list[str]] = {}
        for alias in self.aliases:
            if " " in alias:
                for w in set(alias.split()) & room_words:
                    out.setdefault(w, []).append(alias)
        return {w: tuple(sorted(v, key=len, reverse=True)) for w, v in out.items()}

    def in_object_name(self, words: list[str], i: int) -> bool:
        """Whether ``words[i]``, a one-word room name, is here a word of an object's name ("a bar cart")."""
        for name in self.object_names_with_room_words.get(words[i], ()):
            nw = name.split()
            for j, w in enumerate(nw):
                if w == words[i] and i - j >= 0 and words[i - j : i - j + len(nw)] == nw:
                    return True
        return False

    # --- lexicon --------------------------------------------------------------------------------

    @cached_property
    def attribute_words(self) -> dict[str, str]:
        """Attribute word -> its class (size, shape, material, colour, style, type)."""
        return {w: cls for cls, words in self.lexicon.attribute_words.items() for w in words}

    @cached_property
    def non_objects(self) -> frozenset[str]:
        return frozenset(self.lexicon.non_objects) | frozenset(self.lexicon.non_objects_abstract)
