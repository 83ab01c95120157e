#!/usr/bin/env python3
"""Makes the shaders' parameter layout from its one description (gpu_layout.txt):

  gen_gpu_layout.py gpu_layout.txt OUT.glsl OUT.h

OUT.glsl: the enum constants and the GLSL structs. OUT.h: the C++ structs with the padding
std140 puts between fields, a static_assert of every field's offset and of each struct's
size (the offsets computed here by std140's rules), the enums, the offsets as a table (the
layout test compares them with what the GL driver reports), and each struct as a GLSL
constructor expression (ParaView's shaders take the parameters as a constant)."""
import re
import sys

# std140: type -> (size, alignment, C++ type, GLSL constructor's components)
SCALARS = {
    "int": (4, 4, "std::int32_t", 1),
    "float": (4, 4, "float", 1),
    "vec2": (8, 8, "Vec2f", 2),
    "vec3": (12, 16, "Vec3f", 3),
    "vec4": (16, 16, "Vec4f", 4),
}


def fail(line_number, text):
    sys.exit(f"gpu_layout.txt:{line_number}: {text}")


def parse(path):
    enums, structs, order = {}, {}, []
    current = None
    for number, raw in enumerate(open(path, encoding="utf-8"), 1):
        text, _, comment = raw.partition("#")
        words = text.split()
        if not words:
            continue
        if words[0] == "enum":
            values = []
            for item in words[2:]:
                name, _, value = item.partition("=")
                if not re.fullmatch(r"-?\d+", value):
                    fail(number, f"enum value '{item}' is not NAME=NUMBER")
                values.append((name, int(value)))
            enums[words[1]] = values
            current = None
        elif words[0] == "struct":
            current = words[1]
            structs[current] = []
            order.append(current)
        elif current is not None and len(words) == 2:
            kind, name = words
            if kind not in SCALARS and kind not in structs:
                fail(number, f"unknown type '{kind}'")
            structs[current].append((kind, name, comment.strip()))
        else:
            fail(number, f"cannot read '{raw.strip()}'")
    return enums, structs, order


def layout(structs, name, cache):
    """[(kind, name, comment, offset)], size, alignment of struct `name` under std140."""
    if name in cache:
        return cache[name]
    offset, fields = 0, []
    for kind, field, comment in structs[name]:
        if kind in SCALARS:
            size, align = SCALARS[kind][:2]
        else:
            _, size, align = layout(structs, kind, cache)
        offset = (offset + align - 1) // align * align
        fields.append((kind, field, comment, offset))
        offset += size
    size = (offset + 15) // 16 * 16  # a struct's alignment and size round up to a vec4's
    cache[name] = (fields, size, 16)
    return cache[name]


def flat(structs, name, cache, prefix="", base=0):
    """Every scalar field with its full offset: ("g_c.width", 148)."""
    out = []
    for kind, field, _, offset in layout(structs, name, cache)[0]:
        if kind in SCALARS:
            out.append((prefix + field, base + offset))
        else:
            out += flat(structs, kind, cache, prefix + field + ".", base + offset)
    return out


def camel(name):
    return "".join(part.capitalize() for part in name.split("_"))


def glsl(enums, structs, order, cache):
    out = ["// Generated from src/render/glsl/gpu_layout.txt by gen_gpu_layout.py: do not edit."]
    for enum, values in enums.items():
        prefix = re.sub(r"(?<!^)(?=[A-Z])", "_", enum).upper()
        out += [f"const int {prefix}_{value.upper()} = {number};" for value, number in values]
    for name in order:
        out.append(f"struct {name} {{")
        for kind, field, comment, offset in layout(structs, name, cache)[0]:
            note = f"  // {comment}" if comment else ""
            out.append(f"  {kind} {field};{note}")
        out.append("};")
    return "\n".join(out) + "\n"


def header(enums, structs, order, cache):
    out = [
        "#pragma once",
        "// Generated from src/render/glsl/gpu_layout.txt by gen_gpu_layout.py: do not edit. The",
        "// shaders' parameter blocks (std140) as C++ structs, every offset checked.",
        "#include <cstddef>",
        "#include <cstdint>",
        "#include <cstdio>",
        "#include <string>",
        "",
        "namespace cs::render::gl {",
        "",
        "struct Vec2f {",
        "  float x = 0, y = 0;",
        "};",
        "struct Vec3f {",
        "  float x = 0, y = 0, z = 0;",
        "};",
        "struct alignas(16) Vec4f {",
        "  float x = 0, y = 0, z = 0, w = 0;",
        "};",
        "",
    ]
    for enum, values in enums.items():
        members = ", ".join(f"{value} = {number}" for value, number in values)
        out.append(f"enum class Gpu{enum} : std::int32_t {{ {members} }};")
    out.append("")
    for name in order:
        fields, size, _ = layout(structs, name, cache)
        out.append(f"struct alignas(16) Gpu{name} {{")
        at, pad = 0, 0
        for kind, field, comment, offset in fields:
            if offset > at:
                out.append(f"  char padding_{pad}[{offset - at}] = {{}};  // std140 aligns the next field")
                pad += 1
            cpp = SCALARS[kind][2] if kind in SCALARS else f"Gpu{kind}"
            default = "{}" if kind not in ("int", "float") else "0"
            note = f"  // {comment}" if comment else ""
            out.append(f"  {cpp} {field} = {default};{note}")
            at = offset + (SCALARS[kind][0] if kind in SCALARS else layout(structs, kind, cache)[1])
        out.append("};")
        for kind, field, _, offset in fields:
            out.append(f"static_assert(offsetof(Gpu{name}, {field}) == {offset});")
        out.append(f"static_assert(sizeof(Gpu{name}) == {size});")
        out.append("")
    out += [
        "// Each scalar field's offset in its struct, by its GLSL name (\"g_c.width\").",
        "struct GpuField {",
        "  const char* name;",
        "  std::size_t offset;",
        "};",
    ]
    for name in order:
        rows = ", ".join(f'{{"{path}", {offset}}}' for path, offset in flat(structs, name, cache))
        out.append(f"inline constexpr GpuField k{name}Fields[] = {{{rows}}};")
    out += [
        "",
        "namespace glsl_value_detail {",
        "// A GLSL float literal that reads back to the same float.",
        "inline std::string real(float v) {",
        "  char b[48];",
        '  std::snprintf(b, sizeof b, "%.9g", static_cast<double>(v));',
        "  std::string s = b;",
        '  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";',
        "  return s;",
        "}",
        "inline std::string value(std::int32_t v) { return std::to_string(v); }",
        "inline std::string value(float v) { return real(v); }",
        'inline std::string value(const Vec2f& v) { return "vec2(" + real(v.x) + ", " + real(v.y) + ")"; }',
        'inline std::string value(const Vec3f& v) { return "vec3(" + real(v.x) + ", " + real(v.y) + ", " + real(v.z) + ")"; }',
        "inline std::string value(const Vec4f& v) {",
        '  return "vec4(" + real(v.x) + ", " + real(v.y) + ", " + real(v.z) + ", " + real(v.w) + ")";',
        "}",
    ]
    for name in order:
        fields = layout(structs, name, cache)[0]
        parts = ' + ", " + '.join(f"value(p.{field})" for _, field, _, _ in fields)
        out.append(f'inline std::string value(const Gpu{name}& p) {{ return "{name}(" + {parts} + ")"; }}')
    out += [
        "}  // namespace glsl_value_detail",
        "",
        "// A struct as a GLSL constructor expression: \"ShadingParams(1, 0, ...)\".",
        "template <class T>",
        "std::string glsl_value(const T& v) {",
        "  return glsl_value_detail::value(v);",
        "}",
        "",
        "}  // namespace cs::render::gl",
    ]
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: gen_gpu_layout.py gpu_layout.txt OUT.glsl OUT.h")
    enums, structs, order = parse(sys.argv[1])
    cache = {}
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write(glsl(enums, structs, order, cache))
    with open(sys.argv[3], "w", encoding="utf-8") as f:
        f.write(header(enums, structs, order, cache))


if __name__ == "__main__":
    main()
