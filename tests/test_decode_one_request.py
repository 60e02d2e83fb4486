"""One request's decode (the default answer a user waits for) computes less, not otherwise:
each lever here against what it replaced, to the bit."""
import torch


def test_one_examples_node_reads_are_made_at_the_first_step_and_equal_the_sparse_read(glove):
    """Decoding one example on a small map, Translator.embed_walks makes every node's
    location read at its first call, in one product, and they are the sparse weights' reads
    bit for bit; a frontier of several nodes is still read when first met."""
    from conftest import location_read_case
    from navplan.data.location import sparse_weights_at
    model, m, (here, room, both) = location_read_case(glove)
    h = model.config.hidden

    class Mem:      # one example's context, its rows sharing it
        context = torch.randn(1, 4, h)
        location_rows = None
        location_reads = None
    mem, ids = Mem(), torch.tensor([3, 4, 5])
    read_rows, made = [], []
    real = model._location_rows
    model._location_rows = lambda *a: read_rows.append(len(a[2])) or real(*a)
    with torch.inference_mode():
        for walks in ([(m, here), (m, room), (m, here)], [(m, room), (m, here), (m, both)],
                      [(m, both), (m, here), (m, room)]):
            read_rows.clear()
            got = model.embed_walks(ids, mem, walks)
            made.append(list(read_rows))
            want = model.embed_behaviors(ids, None, sparse_weights_at(walks), Mem())
            assert torch.equal(got, want)
    # the first call: every node's (the four triplets each leave one node); the second only
    # the frontier of two nodes (2 triplets leave them); the third none
    assert made == [[4], [2], []]
