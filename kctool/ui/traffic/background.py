"""Which traffic is background: what the engineer did not ask for.

The map's status polling and live subscription, the order builder's follower, subscription
renewals (0xB1 the session core sends itself) and the pushes they bring (0xAF/0xB0 without an
exchange). The traffic log tags such rows and hides them unless "Show background traffic" is on.

Senders mark their exchanges by tag: a tag with ``background = True``, or one of the tag tuples
below (``("map", "poll", vehicle)``), is background.
"""

from __future__ import annotations

from typing import Any

#: (owner, purpose) prefixes of the tag tuples automatic senders use
BACKGROUND_TAG_PREFIXES = frozenset({("map", "poll"), ("map", "live"), ("order", "follow"), ("order", "status")})
#: replies that arrive unasked when subscribed (0xB1)
PUSH_CODES = frozenset({0xAF, 0xB0})


def is_background_tag(tag: Any) -> bool:
    if tag is None:
        return False
    if getattr(tag, "background", False):
        return True
    if type(tag).__name__ == "_SubscriptionTag":  # a renewal the session core sends by itself
        return True
    return isinstance(tag, tuple) and tuple(tag[:2]) in BACKGROUND_TAG_PREFIXES


def is_background(exchange: Any, code: int | None, received: bool) -> bool:
    """A logged datagram of `exchange` (None: not part of one) with command `code`; an
    unmatched 0xAF/0xB0 (a push for a subscription the session no longer holds) counts too."""
    if exchange is None:
        return received and code in PUSH_CODES
    return is_background_tag(getattr(exchange, "tag", None))
