"""inspect.signature for the extension's callables: thin Python wrappers with a __signature__.

pybind11's functions are builtins without __text_signature__, so inspect.signature (and help(),
IDEs, Dask, IPython's completion) find no signature. CPython parses a text signature only from a
docstring in its own "name(a, b=1)\\n--\\n\\n" form, which has no annotations and would replace
the signatures pybind11 writes (which stubgen and the stubs are made from); a builtin takes no
__signature__ attribute. So install() replaces, once at import:
  - each public function of the package (sipline.rnea, ...) by a Python function forwarding to
    the builtin (*args, **kwargs: the C++ side keeps its argument checks, defaults and errors);
  - each public method and static method of the extension's classes likewise (on the class, so
    instances bind it as before);
  - each class's constructor by the class's __signature__ (no wrapper: Interval(...) and the
    Taylor models are built in loops and keep their cost).
Each wrapper's __signature__ is parsed from the signature line pybind11 put in its docstring, with
the annotations the .pyi stubs show (make_stubs.py applies stub_annotation / stub_return, the same
fixes): text, as `from __future__ import annotations` leaves them. Defaults are the values where
pybind11's text is a literal, otherwise a marker whose repr is `...`. An overloaded callable's
signature is its overloads merged by position: a parameter every overload names alike keeps its
name, its annotation the Union of theirs; one the overloads name differently is positional-only
and named `a_or_b`; one only some overloads take defaults to `...`. The docstring keeps the
overloads' own signatures; a single signature's line is dropped (help() prints the signature).
uninstall() puts the builtins back (make_stubs.py, so that stubgen reads pybind11's originals).
"""

import ast
import inspect
import re

_PREFIX = "sipline._sipline."
# Functions that return a py::object (pybind11: object) of a known class.
RETURNS = {"from_urdf": "Model", "model": "Model"}


def valid(text):
    try:
        ast.parse(text, mode="eval")
        return True
    except SyntaxError:
        return False


def stub_annotation(text, name=None):
    """A parameter's or attribute's annotation as the stubs write it."""
    text = text.replace(_PREFIX, "").replace("numpy.ndarray[numpy.float64]",
                                             "numpy.typing.NDArray[numpy.float64]")
    if text == "os.PathLike":
        text = "Union[str, os.PathLike[str]]"
    if name == "frame" and text == "handle":
        text = "Union[str, int]"  # a name or an index
    return text if valid(text) else "Any"


def stub_return(text, function=None):
    """A return annotation as the stubs write it."""
    text = text.replace(_PREFIX, "").replace("numpy.ndarray[numpy.float64]",
                                             "numpy.typing.NDArray[numpy.float64]")
    if not valid(text):
        text = "Any"
    text = re.sub(r"\bobject\b", "Any", text)
    return RETURNS.get(function, text)


def split_top(text):
    """text split at the commas outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, None, ""
    for c in text:
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
            continue
        cur += c
    if cur.strip():
        parts.append(cur.strip())
    return parts


class _Default:
    """A default pybind11 shows as a non-literal (an object's repr): printed as `...`."""

    def __repr__(self):
        return "..."


_UNKNOWN = _Default()


def _default(text):
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        return _UNKNOWN


def _parameters(text):
    """[(name, kind, annotation or None, default or empty)] of a pybind11 signature's
    parameter list."""
    out, kind = [], inspect.Parameter.POSITIONAL_OR_KEYWORD
    for part in split_top(text):
        if part == "/":
            out = [(n, inspect.Parameter.POSITIONAL_ONLY, a, d) for n, _, a, d in out]
            continue
        if part == "*":
            kind = inspect.Parameter.KEYWORD_ONLY
            continue
        m = re.match(r"^(\*{0,2})(\w+)(?:\s*:\s*(.*?))?(?:\s+=\s+(.*))?$", part, re.S)
        if not m:
            raise ValueError(f"unparsed parameter {part!r}")
        stars, name, annotation, default = m.groups()
        if stars == "*":
            out.append((name, inspect.Parameter.VAR_POSITIONAL, None, inspect.Parameter.empty))
            kind = inspect.Parameter.KEYWORD_ONLY
            continue
        if stars == "**":
            out.append((name, inspect.Parameter.VAR_KEYWORD, None, inspect.Parameter.empty))
            continue
        this = kind
        if re.fullmatch(r"arg\d+", name):  # no py::arg: pybind11 takes it by position only
            this = inspect.Parameter.POSITIONAL_ONLY
        if name == "self":
            annotation = None  # as the stubs write it
        elif annotation is not None:
            annotation = stub_annotation(annotation, name)
        out.append((name, this, annotation,
                    inspect.Parameter.empty if default is None else _default(default)))
    return out


def overloads(doc, name):
    """[(parameters, return annotation)] of the signature lines pybind11 wrote for `name`."""
    found = re.findall(rf"^(?:\d+\. )?{re.escape(name)}\((.*)\) -> (.*)$", doc or "", re.M)
    return [(_parameters(params), stub_return(ret, name)) for params, ret in found]


def _union(texts):
    distinct = list(dict.fromkeys(t for t in texts if t is not None))
    if not distinct:
        return inspect.Parameter.empty
    return distinct[0] if len(distinct) == 1 else f"Union[{', '.join(distinct)}]"


def merge(found):
    """One inspect.Signature for the overloads `found` (see the module's docstring)."""
    if len(found) == 1:
        params, ret = found[0]
        return inspect.Signature(
            [inspect.Parameter(n, k, default=d,
                               annotation=inspect.Parameter.empty if a is None else a)
             for n, k, a, d in params], return_annotation=ret)
    width = max(len(p) for p, _ in found)
    merged = []
    for i in range(width):
        here = [p[i] for p, _ in found if len(p) > i]
        names = list(dict.fromkeys(n for n, _, _, _ in here))
        kinds = {k for _, k, _, _ in here}
        annotation = _union([a for _, _, a, _ in here])
        if len(names) > 1:
            merged.append([("_or_".join(names)), inspect.Parameter.POSITIONAL_ONLY, annotation,
                           inspect.Parameter.empty])
            for earlier in merged:  # positional-only parameters come first
                if earlier[1] == inspect.Parameter.POSITIONAL_OR_KEYWORD:
                    earlier[1] = inspect.Parameter.POSITIONAL_ONLY
        else:
            kind = kinds.pop() if len(kinds) == 1 else inspect.Parameter.POSITIONAL_OR_KEYWORD
            merged.append([names[0], kind, annotation, inspect.Parameter.empty])
        defaults = [d for _, _, _, d in here]
        if len(here) < len(found) or any(d is not inspect.Parameter.empty for d in defaults):
            same = len(here) == len(found) and all(d == defaults[0] for d in defaults)
            merged[-1][3] = defaults[0] if same else _UNKNOWN
    return inspect.Signature(
        [inspect.Parameter(n, k, default=d, annotation=a) for n, k, a, d in merged],
        return_annotation=_union([r for _, r in found]))


def signature(function, name):
    """function's inspect.Signature from its pybind11 docstring, or None without one."""
    found = overloads(function.__doc__, name)
    return merge(found) if found else None


def _doc(doc, name):
    """The docstring without the signature line help() now prints above it (an overloaded
    function's "name(*args, **kwargs)"; its overloads' own lines stay)."""
    lines = (doc or "").split("\n")
    if lines and re.match(rf"^{re.escape(name)}\(.*\)( -> .*)?$", lines[0]):
        lines = lines[1:]
    return "\n".join(lines).strip("\n")


def _wrapper(builtin, name, qualname, sig):
    def wrapper(*args, **kwargs):
        # pybind11 takes ~0.45 us more for an empty keyword dict than for none (an overloaded
        # Interval.contains: 0.6 against 0.15 us a call); without keywords the wrapper costs
        # ~0.03 us.
        return builtin(*args, **kwargs) if kwargs else builtin(*args)

    wrapper.__name__ = name
    wrapper.__qualname__ = qualname
    wrapper.__module__ = "sipline"
    wrapper.__doc__ = _doc(builtin.__doc__, name)
    wrapper.__signature__ = sig
    wrapper.__wrapped__ = builtin
    return wrapper


def _is_builtin(value):
    return type(value).__name__ == "builtin_function_or_method"


_INSTALLED = []  # (owner, name, original), for uninstall()
_NO_CONSTRUCTOR = inspect.Signature([
    inspect.Parameter("args", inspect.Parameter.VAR_POSITIONAL),
    inspect.Parameter("kwargs", inspect.Parameter.VAR_KEYWORD)])


_MISSING = object()


def _set(owner, name, value, is_dict=False):
    if is_dict:
        _INSTALLED.append((owner, name, owner.get(name, _MISSING)))
        owner[name] = value
    else:
        _INSTALLED.append((owner, name, vars(owner).get(name, _MISSING)))
        setattr(owner, name, value)



def install(namespace, module):
    """Wraps the public functions of `namespace` (the package's globals) that come from the
    extension `module`, and the methods, static methods and constructors of its classes."""
    if _INSTALLED:
        return
    for name, value in list(namespace.items()):
        if (name.startswith("_") or not _is_builtin(value)
                or getattr(module, name, None) is not value):
            continue
        sig = signature(value, name)
        if sig is not None:
            _set(namespace, name, _wrapper(value, name, name, sig), is_dict=True)
    for cls_name, cls in vars(module).items():
        if not isinstance(cls, type) or cls.__module__ != module.__name__:
            continue
        for name, value in list(vars(cls).items()):
            static = isinstance(value, staticmethod)
            if name.startswith("_") or not (static or type(value).__name__ == "instancemethod"):
                continue
            builtin = value.__func__
            if not _is_builtin(builtin):
                continue
            sig = signature(builtin, name)
            if sig is None:
                continue
            wrapper = _wrapper(builtin, name, f"{cls_name}.{name}", sig)
            _set(cls, name, staticmethod(wrapper) if static else wrapper)
        init = vars(cls).get("__init__")
        if init is not None and type(init).__name__ == "instancemethod":
            sig = signature(init.__func__, "__init__")
            if sig is not None:  # the class's signature: without self
                params = list(sig.parameters.values())[1:]
                _set(cls, "__signature__",
                     sig.replace(parameters=params, return_annotation=inspect.Signature.empty))
        elif "__signature__" not in vars(cls):  # no constructor: created by the library
            _set(cls, "__signature__", _NO_CONSTRUCTOR)


def uninstall():
    """Puts back what install() replaced."""
    while _INSTALLED:
        owner, name, original = _INSTALLED.pop()
        if isinstance(owner, dict):
            if original is _MISSING:
                owner.pop(name, None)
            else:
                owner[name] = original
        elif original is _MISSING:
            delattr(owner, name)
        else:
            setattr(owner, name, original)
