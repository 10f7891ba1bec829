# verification/: exact-arithmetic (CGAL) and collision (FCL) checks; the only place those libraries are linked.
