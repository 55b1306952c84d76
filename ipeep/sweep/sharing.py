"""What the workers of one sweep on a local pool hand each other, worker side: small results that any of them
would compute alike, such as the baseline's trip that every case's cost compares with.

A worker sends a value it shares to the parent (:func:`share`); the parent forwards it to the other workers
(:class:`ipeep.sweep.executors.PoolExecutor`), whose pipe holds it until :func:`shared` looks (:class:`Inbox`).
Nothing here waits for a value: a worker that does not find one computes it. Outside a pool worker (in-process,
Dask) nothing is sent and nothing is found. Values are scoped to a sweep by its token (:func:`enter`).
"""

from __future__ import annotations

from collections import deque
from typing import Any

MAX_SHARED = 64
"""Values the workers of one sweep may share with each other (:func:`share`); beyond, each computes its own."""


class Inbox:
    """A pool worker's end of its pipe: the parent's chunks (and its None) in the order sent, with what the other
    workers of the sweep shared (``("shared", token, key, value)``, forwarded by the parent) set aside as it
    arrives, for :func:`shared`."""

    def __init__(self, conn: Any):
        self.conn = conn
        self.held: deque[Any] = deque()
        self.known: dict[str, Any] = {}
        self.token = ""
        """The sweep whose shared values :attr:`known` holds (a value of another sweep replaces them all)."""

    def _keep(self, message: Any) -> bool:
        """Set aside a shared value (True), or say that ``message`` is for the worker's loop (False)."""
        if not (isinstance(message, tuple) and message[:1] == ("shared",)):
            return False
        _, token, key, value = message
        if token != self.token:
            self.token, self.known = token, {}
        if len(self.known) < MAX_SHARED:
            self.known[key] = value
        return True

    def next(self) -> Any:
        """The next chunk (or None) for the worker's loop; raises EOFError or OSError once the parent is gone."""
        while True:
            message = self.held.popleft() if self.held else self.conn.recv()
            if not self._keep(message):
                return message

    def shared(self, token: str, key: str) -> Any:
        """What was shared under ``key`` in sweep ``token`` and has arrived by now, else None; it waits for no
        value. Messages already in the pipe are read (at most the few the parent has sent), chunks kept for
        :meth:`next`."""
        try:
            while self.conn.poll(0):
                message = self.conn.recv()
                if not self._keep(message):
                    self.held.append(message)
        except (EOFError, OSError):  # the parent is gone: the worker's loop will find out
            pass
        return self.known.get(key) if token == self.token else None


_inbox: Inbox | None = None
"""This process's pipe to its parent while it serves a local pool (:func:`serve`; None elsewhere)."""
_sweep = ""
"""The token of the sweep whose chunk this worker runs (what :func:`share` and :func:`shared` are about)."""


def share(key: str, value: Any) -> None:
    """Offer ``value`` under ``key`` to the other workers of this sweep: the parent forwards it to them at once.

    Only in a worker of a local pool; elsewhere (in-process, Dask) nothing is sent, as every chunk of an
    in-process sweep already shares one process. The first value shared under a key counts, and at most
    :data:`MAX_SHARED` keys per sweep. ``value`` must be small and picklable, and must not depend on which
    worker computed it.
    """
    if _inbox is not None:
        _inbox.conn.send(("share", _sweep, key, value))


def shared(key: str) -> Any:
    """What another worker of this sweep has shared under ``key`` (:func:`share`) and has reached this one, else
    None (always None outside a worker of a local pool). It waits for no value: one still being computed
    elsewhere, or not forwarded (:data:`ipeep.sweep.executors.MAX_FORWARD_BYTES`), is None here."""
    return None if _inbox is None else _inbox.shared(_sweep, key)


def serve(conn: Any) -> Inbox:
    """Make this process a pool worker that reads its parent's messages from ``conn`` through an :class:`Inbox`."""
    global _inbox
    _inbox = Inbox(conn)
    return _inbox


def enter(token: str) -> None:
    """Say which sweep the chunk this worker now runs belongs to (its shipped context's token)."""
    global _sweep
    _sweep = token
