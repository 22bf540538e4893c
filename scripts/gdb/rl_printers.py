# gdb pretty-printers for Eigen matrices and vectors, and the command rl-row.
#
#   (gdb) print q_
#   $1 = Eigen::Matrix<double,-1,-1> 3x4 = {{0, -0.5, -1, -1.5}, {-1, -1.5, -2, -2.5}, {-2, -2.5, -3, -3.5}}
#   (gdb) print v_
#   $2 = Eigen::Matrix<double,-1,1> 5 = {0.25, 10.25, 20.25, 30.25, 40.25}
#   (gdb) rl-row q_ 2
#   q_.row(2) = {-2, -2.5, -3, -3.5}
#
# Load it with `source scripts/gdb/rl_printers.py` (README, "Stepping through an algorithm in gdb").
# Longer ones are cut, with a count: matrices at RL_MAX_ROWS rows of RL_MAX_COLS entries, vectors
# at RL_MAX_ITEMS entries; change them with e.g. `python RL_MAX_ROWS = 50`.
import re

import gdb
import gdb.printing

RL_MAX_ROWS = 8
RL_MAX_COLS = 10
RL_MAX_ITEMS = 20
ROW_MAJOR = 0x1  # Eigen::RowMajor in the Options template argument


def _template_ints(type_):
    """Scalar type and (Rows, Cols, Options) of an Eigen::Matrix or Eigen::Array type."""
    try:
        return type_.template_argument(0), [int(type_.template_argument(i)) for i in (1, 2, 3)]
    except (gdb.error, RuntimeError):  # some gdb versions give no non-type arguments
        args = re.search(r"<[^,]+,\s*(-?\d+),\s*(-?\d+),\s*(-?\d+)", type_.tag)
        return type_.template_argument(0), [int(x) for x in args.groups()]


def _number(value):
    code = value.type.strip_typedefs().code
    if code == gdb.TYPE_CODE_FLT:
        return format(float(value), ".10g")
    if code == gdb.TYPE_CODE_BOOL:
        return "true" if bool(value) else "false"
    return str(int(value)) if code == gdb.TYPE_CODE_INT else str(value)


class EigenMatrix:
    def __init__(self, val):
        if val.type.strip_typedefs().code in (gdb.TYPE_CODE_REF, gdb.TYPE_CODE_RVALUE_REF):
            val = val.referenced_value()
        type_ = val.type.strip_typedefs().unqualified()
        scalar, (rows, cols, options) = _template_ints(type_)
        storage = val["m_storage"]
        fields = {f.name for f in storage.type.strip_typedefs().fields()}
        self.rows = int(storage["m_rows"]) if "m_rows" in fields else rows
        self.cols = int(storage["m_cols"]) if "m_cols" in fields else cols
        data = storage["m_data"]
        if data.type.strip_typedefs().code != gdb.TYPE_CODE_PTR:  # fixed size: plain_array
            data = data["array"][0].address
        self.data = data.cast(scalar.pointer())
        self.row_major = bool(options & ROW_MAJOR)
        self.vector = rows == 1 or cols == 1
        name = type_.tag.split("<")[0]
        self.title = "{}<{},{},{}{}>".format(name, scalar, rows, cols,
                                              ",RowMajor" if self.row_major else "")

    def at(self, i, j):
        k = i * self.cols + j if self.row_major else j * self.rows + i
        return _number((self.data + k).dereference())

    def row(self, i, limit=None):
        n = self.cols if limit is None else min(self.cols, limit)
        text = ", ".join(self.at(i, j) for j in range(n))
        more = " ... {} more".format(self.cols - n) if n < self.cols else ""
        return "{" + text + ("," if more else "") + more + "}"

    def to_string(self):
        n = self.rows * self.cols
        size = str(n) if self.vector else "{}x{}".format(self.rows, self.cols)
        if n == 0 or int(self.data) == 0:
            return "{} {} = {{}}".format(self.title, size)
        if self.vector:
            shown = min(n, RL_MAX_ITEMS)
            items = [_number((self.data + k).dereference()) for k in range(shown)]
            more = ", ... {} more".format(n - shown) if shown < n else ""
            return "{} {} = {{{}{}}}".format(self.title, size, ", ".join(items), more)
        shown = min(self.rows, RL_MAX_ROWS)
        rows = [self.row(i, RL_MAX_COLS) for i in range(shown)]
        more = ", ... {} more rows".format(self.rows - shown) if shown < self.rows else ""
        return "{} {} = {{{}{}}}".format(self.title, size, ", ".join(rows), more)


class RlRow(gdb.Command):
    """Print one row of an Eigen matrix in full: rl-row MATRIX ROW, e.g. rl-row q_ t.state."""

    def __init__(self):
        super().__init__("rl-row", gdb.COMMAND_DATA, gdb.COMPLETE_EXPRESSION)

    def invoke(self, argument, from_tty):
        parts = argument.rsplit(None, 1)
        if len(parts) != 2:
            raise gdb.GdbError("usage: rl-row MATRIX ROW   (e.g. rl-row q_ 3)")
        matrix = EigenMatrix(gdb.parse_and_eval(parts[0]))
        i = int(gdb.parse_and_eval(parts[1]))
        if not 0 <= i < matrix.rows:
            raise gdb.GdbError("row {} is outside 0..{}".format(i, matrix.rows - 1))
        gdb.write("{}.row({}) = {}\n".format(parts[0], i, matrix.row(i)))


def _build():
    printers = gdb.printing.RegexpCollectionPrettyPrinter("rl-eigen")
    printers.add_printer("Eigen::Matrix", r"^Eigen::Matrix<.*>$", EigenMatrix)
    printers.add_printer("Eigen::Array", r"^Eigen::Array<.*>$", EigenMatrix)
    return printers


gdb.printing.register_pretty_printer(None, _build(), replace=True)
RlRow()
