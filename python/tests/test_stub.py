"""gaitopt.pyi agrees with the module, name by name and signature by signature (issue 28).

The stub is read with `ast`; the module is looked at alive. Both sides are reduced to the same
description, which `check` compares:
- the public names of the module (functions, classes, attributes such as __version__; the
  import machinery's dunders aside) and of the stub (its plain `X = ...` assignments are type
  aliases of the stub alone, `x: T` declares a module attribute);
- each class's bases and its own members (public names, and the dunders the binding defines,
  such as __init__ and __exit__), each with its kind: method, staticmethod, classmethod,
  read-only property, read-write property (a stub @property with an @x.setter), attribute;
- each function's and method's parameters: names, order, kind (positional-only,
  positional-or-keyword, keyword-only, *args, **kwargs) and default (whether there is one, and
  its value when both sides spell a literal; a stub's `...` accepts any). pybind11 functions have
  no inspect.signature: their docstring's first line, `name(arg: type = default) -> ret` (pybind11
  2.10), is parsed instead, and an overloaded function's `1. name(...)`, `2. name(...)` lines
  under "Overloaded function."; the stub then has one @overload per overload, in the module's
  order, or one `(*args, **kwargs)` signature that covers them all. The names pybind11 makes up
  for unnamed arguments (arg0, arg1, ...) cannot be passed by keyword: the stub must make those
  parameters positional-only (with `/`), under any name. The names of *args and **kwargs are not
  compared (pybind11 always writes *args and **kwargs).
Types are not compared, except a module attribute's builtin type (`__version__: str`).

The checker is tested too: on broken copies of the stub and on a made-up overloaded module.
"""

import ast
import builtins
import inspect
import os
import re
import textwrap
import types

import pytest

import gaitopt

STUB = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "gaitopt.pyi")

# What the import machinery puts in every module: not part of the module's interface.
MODULE_DUNDERS = {"__name__", "__doc__", "__package__", "__loader__", "__spec__", "__file__",
                  "__cached__", "__builtins__", "__path__"}

POSITIONAL_ONLY = "positional-only"
POSITIONAL = "positional-or-keyword"
KEYWORD_ONLY = "keyword-only"
VAR_POSITIONAL = "*args"
VAR_KEYWORD = "**kwargs"

NO_DEFAULT = object()  # no default
ANY_DEFAULT = object()  # a default whose value is not compared (not a literal, or the stub's ...)


class Param:
    """One parameter: name, kind, default (NO_DEFAULT, ANY_DEFAULT or the value), and whether
    its name is made up (pybind11's argN: any name goes, but only positional-only)."""

    def __init__(self, name, kind, default=NO_DEFAULT, text=None, made_up=False):
        self.name, self.kind, self.default, self.made_up = name, kind, default, made_up
        self.text = text  # the default as written

    def __str__(self):
        if self.kind == VAR_POSITIONAL:
            return "*" + self.name
        if self.kind == VAR_KEYWORD:
            return "**" + self.name
        if self.default is NO_DEFAULT:
            return self.name
        return f"{self.name}={self.text}"


def format_signature(params):
    """(a, b=1, /, c, *, d=2, **kwargs), as Python spells it."""
    parts = []
    for i, p in enumerate(params):
        if p.kind == KEYWORD_ONLY and (i == 0 or params[i - 1].kind not in (KEYWORD_ONLY,
                                                                            VAR_POSITIONAL)):
            parts.append("*")
        parts.append(str(p))
        if p.kind == POSITIONAL_ONLY and (i + 1 == len(params)
                                          or params[i + 1].kind != POSITIONAL_ONLY):
            parts.append("/")
    return "(" + ", ".join(parts) + ")"


def literal(text):
    """The value a default's text spells, or ANY_DEFAULT when it is no literal."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
        return ANY_DEFAULT


# --- pybind11's signatures ----------------------------------------------------------------------

OPENING, CLOSING = "([{", ")]}"


def split_top_level(text, separator=","):
    """text split at the separators outside brackets, quotes and <...> reprs."""
    parts, depth, angle, quote, start, i = [], 0, 0, None, 0, 0
    while i < len(text):
        c = text[i]
        if quote:
            if c == "\\":
                i += 1
            elif c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in OPENING:
            depth += 1
        elif c in CLOSING:
            depth -= 1
        elif c == "<":
            angle += 1
        elif c == ">" and angle and text[i - 1] != "-":
            angle -= 1
        elif c == separator and depth == 0 and angle == 0:
            parts.append(text[start:i])
            start = i + 1
        i += 1
    parts.append(text[start:])
    return [part.strip() for part in parts]


def closing_parenthesis(text, start):
    """Index of the ')' that closes the '(' at text[start], or -1."""
    depth, quote, i = 0, None, start
    while i < len(text):
        c = text[i]
        if quote:
            if c == "\\":
                i += 1
            elif c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c in OPENING:
            depth += 1
        elif c in CLOSING:
            depth -= 1
            if depth == 0:
                return i
        i += 1
    return -1


def parse_pybind11_signature(name, line):
    """The parameters of `name(...) -> ret`, one line of a pybind11 docstring, or None."""
    if not line.startswith(name + "("):
        return None
    end = closing_parenthesis(line, len(name))
    if end < 0:
        return None
    inside = line[len(name) + 1:end].strip()
    params, kind = [], POSITIONAL
    for part in (split_top_level(inside) if inside else []):
        if part == "/":
            for p in params:
                p.kind = POSITIONAL_ONLY
            continue
        if part == "*":
            kind = KEYWORD_ONLY
            continue
        if part.startswith("**"):
            params.append(Param(part[2:].split(":")[0].strip(), VAR_KEYWORD))
            continue
        if part.startswith("*"):
            params.append(Param(part[1:].split(":")[0].strip(), VAR_POSITIONAL))
            kind = KEYWORD_ONLY
            continue
        pieces = split_top_level(part, "=")
        head, default = pieces[0], "=".join(pieces[1:]).strip() if len(pieces) > 1 else None
        param_name = head.split(":")[0].strip()
        if not re.fullmatch(r"[A-Za-z_]\w*", param_name):
            return None
        made_up = re.fullmatch(r"arg\d+", param_name) is not None
        params.append(Param(param_name, POSITIONAL_ONLY if made_up else kind,
                            NO_DEFAULT if default is None else literal(default), default, made_up))
    return params


def pybind11_signatures(name, doc):
    """[parameters] of each signature a pybind11 docstring shows (one per overload), or None."""
    lines = (doc or "").splitlines()
    if len(lines) >= 2 and lines[0] == f"{name}(*args, **kwargs)" \
            and lines[1] == "Overloaded function.":
        found = []
        for line in lines[2:]:
            match = re.match(rf"(\d+)\. ({re.escape(name)}\(.*)$", line)
            if match and int(match.group(1)) == len(found) + 1:
                found.append(parse_pybind11_signature(name, match.group(2)))
        return found if found and all(p is not None for p in found) else None
    params = parse_pybind11_signature(name, lines[0]) if lines else None
    return None if params is None else [params]


INSPECT_KINDS = {
    inspect.Parameter.POSITIONAL_ONLY: POSITIONAL_ONLY,
    inspect.Parameter.POSITIONAL_OR_KEYWORD: POSITIONAL,
    inspect.Parameter.KEYWORD_ONLY: KEYWORD_ONLY,
    inspect.Parameter.VAR_POSITIONAL: VAR_POSITIONAL,
    inspect.Parameter.VAR_KEYWORD: VAR_KEYWORD,
}


def module_signatures(name, function):
    """[parameters] per overload of a module's function (self included), or an error text."""
    found = pybind11_signatures(name, getattr(function, "__doc__", None))
    if found is not None:
        return found
    if not (inspect.isfunction(function) or inspect.ismethod(function)):
        first = (getattr(function, "__doc__", None) or "").split("\n")[0]
        return (f"binding has no signature: its docstring does not start with pybind11's "
                f"'{name}(...)' line (first line: {first!r})")
    signature = inspect.signature(function)
    params = []
    for p in signature.parameters.values():
        default = NO_DEFAULT if p.default is inspect.Parameter.empty else p.default
        params.append(Param(p.name, INSPECT_KINDS[p.kind], default,
                            None if default is NO_DEFAULT else repr(default)))
    return [params]


# --- the two descriptions ------------------------------------------------------------------------
# A description: {name: Entry}; an Entry has a kind ('class', 'function', 'attribute' at module
# level; 'method', 'staticmethod', 'classmethod', 'read-only property', 'read-write property',
# 'attribute', 'class' in a class), and, for what it is:
#   signatures: [[Param]] (self removed from methods), or an error text;
#   overloaded: the stub used @overload;
#   bases: [name] and members: {name: Entry} of a class;
#   annotation: the stub's annotation text / value: the module's value, of an attribute.


class Entry:
    def __init__(self, kind, **fields):
        self.kind = kind
        self.signatures = fields.get("signatures")
        self.overloaded = fields.get("overloaded", False)
        self.bases = fields.get("bases", [])
        self.members = fields.get("members", {})
        self.annotation = fields.get("annotation")
        self.value = fields.get("value")
        self.line = fields.get("line")


def drop_self(signatures):
    """The signatures without their first parameter (self / cls), or an error text."""
    if isinstance(signatures, str):
        return signatures
    result = []
    for params in signatures:
        if not params or params[0].kind not in (POSITIONAL_ONLY, POSITIONAL):
            return "method takes no self parameter"
        result.append(params[1:])
    return result


def is_pybind11_function(value):
    """A pybind11 function or method (a builtin whose docstring starts with its signature)."""
    function = getattr(value, "__func__", value)
    return (inspect.isbuiltin(function) or type(function).__name__ == "instancemethod") and \
        bool(getattr(function, "__doc__", None))


def describe_module_member(name, value):
    """The Entry of one attribute of a module's class."""
    if isinstance(value, property):
        return Entry("read-only property" if value.fset is None else "read-write property")
    if isinstance(value, staticmethod):
        return Entry("staticmethod", signatures=module_signatures(name, value.__func__))
    if isinstance(value, classmethod):
        return Entry("classmethod",
                     signatures=drop_self(module_signatures(name, value.__func__)))
    if inspect.isclass(value):
        return Entry("class")
    if callable(value):
        return Entry("method", signatures=drop_self(module_signatures(name, value)))
    return Entry("attribute", value=value)


def describe_module(module):
    """The description of a live module."""
    found = {}
    for name, value in vars(module).items():
        if name in MODULE_DUNDERS or (name.startswith("_") and not name.startswith("__")):
            continue
        if inspect.isclass(value):
            members = {}
            for member, attribute in vars(value).items():
                if member.startswith("_"):
                    is_bound_dunder = member.startswith("__") and member.endswith("__") and (
                        is_pybind11_function(attribute) or isinstance(attribute, property))
                    if not is_bound_dunder:
                        continue  # __doc__, __module__, the default __init__ (no constructor)
                members[member] = describe_module_member(member, attribute)
            bases = [base.__name__ for base in value.__bases__
                     if base is not object and base.__name__ != "pybind11_object"]
            found[name] = Entry("class", bases=bases, members=members)
        elif callable(value):
            found[name] = Entry("function", signatures=module_signatures(name, value))
        else:
            found[name] = Entry("attribute", value=value)
    return found


def decorator_names(node):
    """The decorators of a def, as text: 'property', 'overload', 'x.setter', ..."""
    names = []
    for decorator in node.decorator_list:
        text = ast.unparse(decorator)
        names.append(text[len("typing."):] if text.startswith("typing.") else text)
    return names


def stub_params(arguments):
    """The parameters of an ast.arguments."""
    params = []
    positional = arguments.posonlyargs + arguments.args
    defaults = [None] * (len(positional) - len(arguments.defaults)) + list(arguments.defaults)
    for i, (arg, default) in enumerate(zip(positional, defaults)):
        kind = POSITIONAL if i >= len(arguments.posonlyargs) else POSITIONAL_ONLY
        name = arg.arg
        if kind == POSITIONAL and name.startswith("__") and not name.endswith("__"):
            kind, name = POSITIONAL_ONLY, name[2:]  # PEP 484's positional-only spelling
        params.append(stub_param(name, kind, default))
    if arguments.vararg:
        params.append(Param(arguments.vararg.arg, VAR_POSITIONAL))
    for arg, default in zip(arguments.kwonlyargs, arguments.kw_defaults):
        params.append(stub_param(arg.arg, KEYWORD_ONLY, default))
    if arguments.kwarg:
        params.append(Param(arguments.kwarg.arg, VAR_KEYWORD))
    return params


def stub_param(name, kind, default):
    if default is None:
        return Param(name, kind)
    text = ast.unparse(default)
    is_ellipsis = isinstance(default, ast.Constant) and default.value is Ellipsis
    return Param(name, kind, ANY_DEFAULT if is_ellipsis else literal(text), text)


class StubReader:
    """The description of a stub's text; what it cannot read goes to .problems."""

    def __init__(self, text):
        self.problems = []
        self.aliases = set()
        try:
            tree = ast.parse(text)
        except SyntaxError as error:
            self.problems.append(f"gaitopt.pyi:{error.lineno}: not Python: {error.msg}")
            tree = ast.Module(body=[], type_ignores=[])
        self.description = self.read_body(tree.body, "", in_class=False)

    def read_body(self, body, prefix, in_class):
        found, setters = {}, []
        for node in body:
            where = f"{prefix}{getattr(node, 'name', '')}"
            if isinstance(node, (ast.Import, ast.ImportFrom, ast.Pass)) or (
                    isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)):
                continue  # imports, docstrings, ...
            if isinstance(node, ast.ClassDef):
                self.add(found, node.name, self.read_class(node, prefix), prefix, node)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                decorators = decorator_names(node)
                if any(d.endswith((".setter", ".deleter")) for d in decorators):
                    setters.append(node)
                    continue
                entry = self.read_def(node, decorators, where, in_class)
                previous = found.get(node.name)
                if previous is not None and previous.overloaded and entry.overloaded:
                    if isinstance(entry.signatures, str) or isinstance(previous.signatures, str):
                        previous.signatures = entry.signatures if isinstance(
                            entry.signatures, str) else previous.signatures
                    else:
                        previous.signatures.extend(entry.signatures)
                else:
                    self.add(found, node.name, entry, prefix, node)
            elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                annotation = ast.unparse(node.annotation)
                if annotation in ("TypeAlias", "typing.TypeAlias"):
                    self.aliases.add(prefix + node.target.id)
                else:
                    self.add(found, node.target.id, Entry("attribute", annotation=annotation),
                             prefix, node)
            elif isinstance(node, ast.Assign) and all(isinstance(t, ast.Name)
                                                      for t in node.targets):
                for target in node.targets:
                    if in_class:
                        self.add(found, target.id, Entry("attribute"), prefix, node)
                    else:
                        self.aliases.add(target.id)  # a type alias: the stub's own name
            else:
                self.problems.append(f"gaitopt.pyi:{node.lineno}: a statement the checker does "
                                     f"not read ({type(node).__name__}): "
                                     f"{ast.unparse(node).splitlines()[0]}")
        for node in setters:
            entry = found.get(node.name)
            if entry is None or not entry.kind.endswith("property"):
                self.problems.append(f"{prefix}{node.name}: a setter or deleter of no property "
                                     f"(gaitopt.pyi:{node.lineno})")
            elif any(d == f"{node.name}.setter" for d in decorator_names(node)):
                entry.kind = "read-write property"
        return found

    def add(self, found, name, entry, prefix, node):
        if name in found:
            self.problems.append(f"{prefix}{name}: defined twice in the stub (again at line "
                                 f"{node.lineno}; overloads need @overload on each)")
        entry.line = node.lineno
        found[name] = entry

    def read_class(self, node, prefix):
        bases = [ast.unparse(base).split(".")[-1] for base in node.bases]
        bases = [base for base in bases if base != "object"]
        members = self.read_body(node.body, f"{prefix}{node.name}.", in_class=True)
        return Entry("class", bases=bases, members=members)

    def read_def(self, node, decorators, where, in_class):
        overloaded = "overload" in decorators
        known = {"overload", "property", "staticmethod", "classmethod", "abstractmethod"}
        for decorator in decorators:
            if decorator not in known:
                self.problems.append(f"{where}: a decorator the checker does not know: "
                                     f"@{decorator} (gaitopt.pyi:{node.lineno})")
        signatures = [stub_params(node.args)]
        if not in_class:
            return Entry("function", signatures=signatures, overloaded=overloaded)
        if "property" in decorators:
            return Entry("read-only property")
        if "staticmethod" in decorators:
            return Entry("staticmethod", signatures=signatures, overloaded=overloaded)
        kind = "classmethod" if "classmethod" in decorators else "method"
        return Entry(kind, signatures=drop_self(signatures), overloaded=overloaded)


# --- the comparison ------------------------------------------------------------------------------


def same_default(module_param, stub_param):
    a, b = module_param.default, stub_param.default
    if a is ANY_DEFAULT or b is ANY_DEFAULT:
        return True
    return type(a) is type(b) and a == b


def same_name(module_param, stub_param):
    if module_param.kind in (VAR_POSITIONAL, VAR_KEYWORD):
        return stub_param.kind == module_param.kind
    if module_param.made_up:
        return True  # pybind11's argN: any name, positional-only (checked with the kind)
    return module_param.name == stub_param.name


def compare_params(where, module_params, stub_params):
    """The disagreements of one module signature with one stub signature."""
    both = (f"\n    module: {format_signature(module_params)}"
            f"\n    stub:   {format_signature(stub_params)}")
    if len(module_params) != len(stub_params) or not all(
            same_name(m, s) for m, s in zip(module_params, stub_params)):
        return [f"{where}: the parameters differ (names, order or *args/**kwargs){both}"]
    issues = []
    for m, s in zip(module_params, stub_params):
        label = f"parameter {s.name!r}" if not m.made_up else \
            f"parameter {s.name!r} (the module's unnamed {m.name})"
        if m.kind != s.kind:
            issues.append(f"{label} is {m.kind} in the module, {s.kind} in the stub")
        if (m.default is NO_DEFAULT) != (s.default is NO_DEFAULT):
            if m.default is NO_DEFAULT:
                issues.append(f"{label} has no default in the module, the stub gives it {s.text}")
            else:
                issues.append(f"{label} has the default {m.text} in the module, none in the stub")
        elif m.default is not NO_DEFAULT and not same_default(m, s):
            issues.append(f"{label} defaults to {m.text} in the module, to {s.text} in the stub")
    return [f"{where}: {'; '.join(issues)}{both}"] if issues else []


def covers_everything(params):
    return [p.kind for p in params] == [VAR_POSITIONAL, VAR_KEYWORD]


def compare_signatures(where, module_entry, stub_entry):
    ours, theirs = module_entry.signatures, stub_entry.signatures
    if isinstance(ours, str):
        return [f"{where}: the module's {ours}"]
    if isinstance(theirs, str):
        return [f"{where}: the stub's {theirs}"]
    if len(ours) > 1 and not stub_entry.overloaded:
        if len(theirs) == 1 and covers_everything(theirs[0]):
            return []
        listed = "".join(f"\n    {i}. {format_signature(p)}" for i, p in enumerate(ours, 1))
        return [f"{where}: the module has {len(ours)} overloads, the stub one signature "
                f"{format_signature(theirs[0])}; give each an @overload, in this order, or "
                f"write (*args, **kwargs):{listed}"]
    if len(ours) != len(theirs):
        return [f"{where}: the module has {len(ours)} signature(s), the stub {len(theirs)} "
                f"@overload(s):"
                + "".join(f"\n    module {i}. {format_signature(p)}" for i, p in enumerate(ours, 1))
                + "".join(f"\n    stub {i}. {format_signature(p)}"
                          for i, p in enumerate(theirs, 1))]
    problems = []
    for i, (m, s) in enumerate(zip(ours, theirs), 1):
        label = where if len(ours) == 1 else f"{where} (overload {i})"
        problems += compare_params(label, m, s)
    return problems


BUILTIN_TYPES = {"str", "int", "float", "bool", "bytes", "list", "dict", "tuple"}


def compare_entries(where, module_entry, stub_entry):
    if module_entry.kind != stub_entry.kind:
        return [f"{where}: {article(module_entry.kind)} in the module, "
                f"{article(stub_entry.kind)} in the stub (gaitopt.pyi:{stub_entry.line})"]
    problems = []
    if module_entry.kind == "class":
        if module_entry.bases != stub_entry.bases:
            problems.append(f"{where}: bases ({', '.join(module_entry.bases)}) in the module, "
                            f"({', '.join(stub_entry.bases)}) in the stub")
        problems += compare_descriptions(module_entry.members, stub_entry.members, where + ".")
    elif module_entry.signatures is not None:
        problems += compare_signatures(where, module_entry, stub_entry)
    elif module_entry.kind == "attribute" and stub_entry.annotation in BUILTIN_TYPES:
        if type(module_entry.value) is not getattr(builtins, stub_entry.annotation):
            problems.append(f"{where}: the stub says {stub_entry.annotation}, the module's value "
                            f"is {type(module_entry.value).__name__} {module_entry.value!r}")
    return problems


def article(kind):
    return ("an " if kind[0] in "aeiou" else "a ") + kind


def compare_descriptions(module_description, stub_description, prefix="", aliases=()):
    problems = []
    for name, entry in module_description.items():
        if name not in stub_description:
            if prefix + name in aliases:
                problems.append(f"{prefix}{name}: {article(entry.kind)} in the module, a type "
                                f"alias in the stub")
            else:
                problems.append(f"{prefix}{name}: in the module ({entry.kind}), not in the stub")
        else:
            problems += compare_entries(prefix + name, entry, stub_description[name])
    for name, entry in stub_description.items():
        if name.startswith("_") and not name.startswith("__"):
            continue  # the stub's private names, as the module's
        if name not in module_description:
            problems.append(f"{prefix}{name}: in the stub ({entry.kind}, gaitopt.pyi:"
                            f"{entry.line}), not in the module")
    return problems


def check(stub_text, module):
    """Every disagreement of a stub's text with a live module, as readable lines."""
    reader = StubReader(stub_text)
    return reader.problems + compare_descriptions(describe_module(module), reader.description,
                                                  aliases=reader.aliases)


def stub_text():
    with open(STUB, encoding="utf-8") as f:
        return f.read()


# --- the stub against the module -----------------------------------------------------------------


def test_the_stub_agrees_with_the_module():
    problems = check(stub_text(), gaitopt)
    assert not problems, "gaitopt.pyi disagrees with the module:\n" + "\n".join(problems)


def test_the_checker_sees_the_whole_module():
    """The description covers what the module has (a checker that saw nothing would pass)."""
    module = describe_module(gaitopt)
    assert {"__version__", "ode_version", "BudgetExhausted", "Problem", "GaitProblem",
            "Gait2Problem", "TestProblem", "Budget", "RecordedRun", "record_run", "summarize",
            "optimize", "compare", "sweep"} <= set(module)
    assert module["Problem"].members["dimension"].kind == "read-only property"
    assert module["Budget"].members["evaluate"].kind == "method"
    assert [str(p) for p in module["TestProblem"].members["__init__"].signatures[0]] == \
        ["function", "dim=10"]
    assert "__init__" not in module["Problem"].members  # bound no constructor
    stub = StubReader(stub_text()).description
    assert set(stub) == set(module)


# --- the checker on broken copies of the stub ----------------------------------------------------

# (id, text of the stub, its replacement, a disagreement check must then report)
BREAKAGES = [
    ("property_as_method", "    @property\n    def dimension(self) -> int: ...",
     "    def dimension(self) -> int: ...",
     "Problem.dimension: a read-only property in the module, a method in the stub"),
    ("method_as_property", "    def record(self) -> None:",
     "    @property\n    def record(self) -> None:",
     "RecordedRun.record: a method in the module, a read-only property in the stub"),
    ("method_as_staticmethod", "    def record(self) -> None:",
     "    @staticmethod\n    def record() -> None:",
     "RecordedRun.record: a method in the module, a staticmethod in the stub"),
    ("property_with_setter", "    def used(self) -> int: ...",
     "    def used(self) -> int: ...\n    @used.setter\n"
     "    def used(self, value: int) -> None: ...",
     "Budget.used: a read-only property in the module, a read-write property in the stub"),
    ("property_as_attribute", "    @property\n    def folder(self) -> str:",
     "    folder: str\n    @property\n    def folder_(self) -> str:",
     "RecordedRun.folder: a read-only property in the module, an attribute in the stub"),
    ("function_renamed", "def summarize(", "def summarise(",
     "summarize: in the module (function), not in the stub"),
    ("function_added", "def summarize(", "def frobnicate() -> None: ...\n\ndef summarize(",
     "frobnicate: in the stub (function"),
    ("class_renamed", "class TestProblem(Problem):", "class TestFunction(Problem):",
     "TestProblem: in the module (class), not in the stub"),
    ("method_missing", "    def cost(self, x: ArrayLike) -> float:",
     "    def _cost(self, x: ArrayLike) -> float:",
     "Budget.cost: in the module (method), not in the stub"),
    ("method_added", "    def cost(self, x: ArrayLike) -> float:",
     "    def frobnicate(self) -> None: ...\n    def cost(self, x: ArrayLike) -> float:",
     "Budget.frobnicate: in the stub (method"),
    ("attribute_missing", "ode_version: str\n", "",
     "ode_version: in the module (attribute), not in the stub"),
    ("attribute_as_alias", "ode_version: str\n", "ode_version = str\n",
     "ode_version: an attribute in the module, a type alias in the stub"),
    ("attribute_type", "__version__: str", "__version__: int",
     "__version__: the stub says int, the module's value is str"),
    ("wrong_base", "class Gait2Problem(GaitProblem):", "class Gait2Problem(Problem):",
     "Gait2Problem: bases (GaitProblem) in the module, (Problem) in the stub"),
    ("exception_base", "class BudgetExhausted(RuntimeError):", "class BudgetExhausted(Exception):",
     "BudgetExhausted: bases (RuntimeError) in the module, (Exception) in the stub"),
    ("parameter_renamed", "function: str, dim: int = 10", "function: str, size: int = 10",
     "TestProblem.__init__: the parameters differ"),
    ("default_dropped", "function: str, dim: int = 10", "function: str, dim: int",
     "TestProblem.__init__: parameter 'dim' has the default 10 in the module, none in the stub"),
    ("default_added", "function: str, dim: int = 10", "function: str = 'sphere', dim: int = 10",
     "TestProblem.__init__: parameter 'function' has no default in the module"),
    ("default_changed", "function: str, dim: int = 10", "function: str, dim: int = 12",
     "TestProblem.__init__: parameter 'dim' defaults to 10 in the module, to 12 in the stub"),
    ("default_type_changed", "budget: int, seed: int = 1,", "budget: int, seed: int = True,",
     "optimize: parameter 'seed' defaults to 1 in the module, to True in the stub"),
    ("keyword_only_lost", "budget: int, *, threads: int = 1) -> None",
     "budget: int, threads: int = 1) -> None",
     "Budget.__init__: parameter 'threads' is keyword-only in the module, positional-or-keyword"),
    ("keyword_only_added", "function: str, dim: int = 10", "function: str, *, dim: int = 10",
     "TestProblem.__init__: parameter 'dim' is positional-or-keyword in the module, keyword-only"),
    ("order_swapped", "name: str, seed: int, problem", "seed: int, name: str, problem",
     "record_run: the parameters differ"),
    ("parameter_added", "def evaluate(self, x: ArrayLike) -> EvaluationDict:\n        \"\"\"The",
     "def evaluate(self, x: ArrayLike, y: int = 0) -> EvaluationDict:\n        \"\"\"The",
     "Problem.evaluate: the parameters differ"),
    ("kwargs_dropped", "def __init__(self, **settings: Union[float, int, str]) -> None:\n"
     "        \"\"\"Every", "def __init__(self) -> None:\n        \"\"\"Every",
     "GaitProblem.__init__: the parameters differ"),
    ("self_missing", "    def record(self) -> None:", "    def record() -> None:",
     "RecordedRun.record: the stub's method takes no self parameter"),
    ("positional_only_lost", "def __exit__(self, type: Any, value: Any, traceback: Any, /)",
     "def __exit__(self, type: Any, value: Any, traceback: Any)",
     "RecordedRun.__exit__: parameter 'type' (the module's unnamed arg0) is positional-only in "
     "the module, positional-or-keyword in the stub"),
    ("overloads_in_stub", "    def evaluate(self, x: ArrayLike) -> EvaluationDict:\n"
     "        \"\"\"The",
     "    @overload\n    def evaluate(self, x: ArrayLike) -> EvaluationDict: ...\n"
     "    @overload\n    def evaluate(self, x: int) -> EvaluationDict:\n        \"\"\"The",
     "Problem.evaluate: the module has 1 signature(s), the stub 2 @overload(s)"),
    ("defined_twice", "def summarize(", "def optimize() -> None: ...\n\ndef summarize(",
     "optimize: defined twice in the stub"),
    ("unread_statement", "ode_version: str\n", "ode_version: str\nif True:\n    x: int\n",
     "a statement the checker does not read (If)"),
]


@pytest.mark.parametrize("old,new,expected", [b[1:] for b in BREAKAGES],
                         ids=[b[0] for b in BREAKAGES])
def test_the_checker_reports_a_broken_stub(old, new, expected):
    text = stub_text()
    assert text.count(old) == 1, f"the breakage's text is not once in the stub: {old!r}"
    problems = check(text.replace(old, new), gaitopt)
    assert any(expected in problem for problem in problems), \
        f"expected {expected!r} among:\n" + "\n".join(problems)


def test_a_message_names_the_symbol_and_shows_both_signatures():
    text = stub_text().replace("function: str, dim: int = 10", "function: str, dim: int")
    [problem] = check(text, gaitopt)
    assert problem == ("TestProblem.__init__: parameter 'dim' has the default 10 in the module, "
                       "none in the stub\n    module: (function, dim=10)\n"
                       "    stub:   (function, dim)")


# --- the checker on pybind11's formats (overloads, positional-only, odd defaults) ----------------


class FakeBuiltin:
    """Stands for a pybind11 function: only its docstring is read."""

    def __init__(self, doc):
        self.__doc__ = doc

    def __call__(self, *args, **kwargs):
        raise NotImplementedError


def fake_module(**functions):
    module = types.ModuleType("fake")
    for name, doc in functions.items():
        setattr(module, name, FakeBuiltin(doc))
    return module


# What pybind11 2.10 writes for m.def("scale", ...) twice (pybind11.h, initialize_generic).
OVERLOADED = ("scale(*args, **kwargs)\nOverloaded function.\n\n"
              "1. scale(x: float, factor: float = 2.0) -> float\n\nScales a number.\n\n"
              "2. scale(x: List[float], *, factor: float = 2.0, clip: bool = False) "
              "-> List[float]\n\nScales each number.\n")


def test_the_overloads_of_a_pybind11_docstring_are_read():
    [first, second] = pybind11_signatures("scale", OVERLOADED)
    assert format_signature(first) == "(x, factor=2.0)"
    assert format_signature(second) == "(x, *, factor=2.0, clip=False)"


def test_overloads_match_one_stub_overload_each_in_order():
    module = fake_module(scale=OVERLOADED)
    stub = textwrap.dedent("""
        from typing import List, overload
        @overload
        def scale(x: float, factor: float = 2.0) -> float: ...
        @overload
        def scale(x: List[float], *, factor: float = 2.0, clip: bool = False) -> List[float]: ...
        """)
    assert check(stub, module) == []
    reordered = textwrap.dedent("""
        from typing import List, overload
        @overload
        def scale(x: List[float], *, factor: float = 2.0, clip: bool = False) -> List[float]: ...
        @overload
        def scale(x: float, factor: float = 2.0) -> float: ...
        """)
    problems = check(reordered, module)
    assert any(p.startswith("scale (overload 1): the parameters differ") for p in problems), \
        problems
    missing = "\n".join(stub.splitlines()[:4])
    assert check(missing, module) == [
        "scale: the module has 2 signature(s), the stub 1 @overload(s):\n"
        "    module 1. (x, factor=2.0)\n    module 2. (x, *, factor=2.0, clip=False)\n"
        "    stub 1. (x, factor=2.0)"]


def test_one_stub_signature_for_overloads_must_cover_them_all():
    module = fake_module(scale=OVERLOADED)
    assert check("def scale(*args: object, **kwargs: object) -> object: ...", module) == []
    [problem] = check("def scale(x: float, factor: float = 2.0) -> float: ...", module)
    assert problem.startswith("scale: the module has 2 overloads, the stub one signature "
                              "(x, factor=2.0); give each an @overload")


def test_unnamed_arguments_are_positional_only_and_odd_defaults_parse():
    doc = ("odd(arg0: Callable[[int], float], arg1: Dict[str, int] = {'a': 1, 'b': 2}, "
           "text: str = 'x, y = (z', /, when: object = <gaitopt.Clock object at 0x7f00>, "
           "*args, shape: Tuple[int, int] = (3, 4), **kwargs) -> Tuple[int, int]\n\nDoc.\n")
    [params] = pybind11_signatures("odd", doc)
    assert format_signature(params) == ("(arg0, arg1={'a': 1, 'b': 2}, text='x, y = (z', /, "
                                        "when=<gaitopt.Clock object at 0x7f00>, *args, "
                                        "shape=(3, 4), **kwargs)")
    assert [p.kind for p in params] == [POSITIONAL_ONLY] * 3 + [POSITIONAL, VAR_POSITIONAL,
                                                                 KEYWORD_ONLY, VAR_KEYWORD]
    assert params[1].default == {"a": 1, "b": 2} and params[3].default is ANY_DEFAULT
    module = fake_module(odd=doc)
    good = ("def odd(f: object, d: object = {'a': 1, 'b': 2}, text: str = ..., /, when: object = "
            "..., *rest: object, shape: object = (3, 4), **options: object) -> object: ...")
    assert check(good, module) == []
    old_style = good.replace("f: object, d: object", "__f: object, __d: object").replace(
        "text: str = ..., /,", "__text: str = ...,")
    assert check(old_style, module) == []  # PEP 484's __name spelling of positional-only
    problems = check(good.replace(", /,", ","), module)
    assert "odd: parameter 'f' (the module's unnamed arg0) is positional-only in the module, " \
        "positional-or-keyword in the stub" in problems[0]


def test_a_function_without_a_signature_is_reported():
    module = fake_module(mute="Does something.")
    [problem] = check("def mute() -> None: ...", module)
    assert problem.startswith("mute: the module's binding has no signature")


def test_a_property_setter_and_a_static_method_of_a_class():
    class Thing:
        @property
        def size(self):
            return 1

        @size.setter
        def size(self, value):
            pass

        @staticmethod
        def make(count, *, strict=False):
            return Thing()

        limit = 3

    module = types.ModuleType("fake")
    module.Thing = Thing
    stub = textwrap.dedent("""
        class Thing:
            limit: int
            @property
            def size(self) -> int: ...
            @size.setter
            def size(self, value: int) -> None: ...
            @staticmethod
            def make(count: int, *, strict: bool = False) -> "Thing": ...
        """)
    assert check(stub, module) == []
    assert check(stub.replace("    @size.setter\n    def size(self, value: int) -> None: ...\n",
                              ""), module) == [
        "Thing.size: a read-write property in the module, a read-only property in the stub "
        "(gaitopt.pyi:5)"]
    problems = check(stub.replace("strict: bool = False", "strict: bool = True"), module)
    assert problems == ["Thing.make: parameter 'strict' defaults to False in the module, to True "
                        "in the stub\n    module: (count, *, strict=False)\n"
                        "    stub:   (count, *, strict=True)"]
