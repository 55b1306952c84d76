"""The worker side of a sweep's shared values (ipeep.sweep.sharing): what the parent forwards is set aside as
it arrives, chunks keep their order, values of another sweep are not taken, and nothing waits."""

from __future__ import annotations

from ipeep.sweep.sharing import MAX_SHARED, Inbox, shared


def test_outside_a_pool_worker_nothing_is_shared():
    assert shared("k") is None


def test_a_worker_sets_aside_what_others_shared_and_keeps_the_parent_s_chunks_in_order():
    class Pipe:
        def __init__(self, incoming):
            self.incoming = list(incoming)

        def poll(self, timeout):
            return bool(self.incoming)

        def recv(self):
            if not self.incoming:
                raise EOFError
            return self.incoming.pop(0)

    inbox = Inbox(Pipe([(1, "chunk"), ("shared", "t", "k", 7), None]))
    assert inbox.shared("t", "k") == 7 and inbox.shared("t", "j") is None and inbox.shared("u", "k") is None
    assert [inbox.next(), inbox.next()] == [(1, "chunk"), None]
    later = Inbox(Pipe([("shared", "t", "k", 7), (2, "chunk"), ("shared", "u", "k", 8), (3, "chunk")]))
    assert later.next() == (2, "chunk") and later.next() == (3, "chunk")
    assert later.shared("u", "k") == 8 and later.shared("t", "k") is None  # a new sweep's value replaces the old
    many = Inbox(Pipe([("shared", "t", str(i), i) for i in range(MAX_SHARED + 5)]))
    assert many.shared("t", str(MAX_SHARED - 1)) == MAX_SHARED - 1 and many.shared("t", str(MAX_SHARED)) is None
    assert Inbox(Pipe([])).shared("t", "k") is None
