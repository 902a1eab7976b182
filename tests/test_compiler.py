"""The compile step: flags and prelude keep every result bit for bit."""
import ctypes
import ctypes.util
import itertools
import os
import struct

import pytest

from runtime import compiler


@pytest.fixture(scope="module")
def tiny_pow(tmp_path_factory):
    """A generated-style source calling pow, compiled through the tmdyn cache (prelude and flags)."""
    root = tmp_path_factory.mktemp("pow")
    src = root / "tiny_pow.c"
    src.write_text("#include <math.h>\ndouble tiny_pow(double x, double y) { return pow(x, y); }\n"
                   "double tiny_pow_9(double x) { return pow(x, 1.1111111111111112e+00); }\n")
    old = os.environ.get("TMDYN_CACHE_DIR")
    os.environ["TMDYN_CACHE_DIR"] = str(root / "cache")
    try:
        lib = ctypes.CDLL(str(compiler.compile_shared_library(src, "tiny_pow").path))
    finally:
        if old is None:
            os.environ.pop("TMDYN_CACHE_DIR")
        else:
            os.environ["TMDYN_CACHE_DIR"] = old
    for name, nargs in (("tiny_pow", 2), ("tiny_pow_9", 1)):
        getattr(lib, name).restype = ctypes.c_double
        getattr(lib, name).argtypes = [ctypes.c_double] * nargs
    return lib


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


def test_prelude_pow_is_bitwise_the_library_pow(tiny_pow):
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    libm.pow.restype, libm.pow.argtypes = ctypes.c_double, [ctypes.c_double, ctypes.c_double]
    inf, nan = float("inf"), float("nan")
    bases = [0.0, -0.0, 1e-300, 3.7e-6, 1.0, 2.5, -2.5, -1e-7, inf, -inf, nan, 5e-324]
    exponents = [10 / 9, 8 / 9, 0.5, 1.0, 2.0, 3.0, 5.0, 0.13, -0.13, -1.0, -3.0, -1.5, 0.0, -0.0, inf, -inf, nan,
                 1e300, 7.0, 4.0]
    for x, y in itertools.product(bases, exponents):
        assert bits(tiny_pow.tiny_pow(x, y)) == bits(libm.pow(x, y)), (x, y)
    for x in bases:
        assert bits(tiny_pow.tiny_pow_9(x)) == bits(libm.pow(x, 1.1111111111111112)), x


def test_flags_keep_ieee_semantics():
    assert not any("fast-math" in f or "finite-math" in f or "unsafe" in f for f in compiler.FLAGS)
    flags = compiler.compiler_flags(compiler.find_compiler())
    assert flags[:len(compiler.BASE_FLAGS)] == compiler.BASE_FLAGS
    assert set(flags) <= set(compiler.FLAGS)
