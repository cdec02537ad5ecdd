//! The words each language reserves, which no generated identifier may be: keywords, names a
//! program sees without declaring them (Python's builtins, Rust's prelude), and in C every
//! identifier and macro of the standard headers a user may include beside the generated file,
//! with the prefixes the standard reserves for them. The generated code's own names (`q`, `T`
//! …) are added by each language's writer.
//!
//! Each list is exact words; [`c`] adds the reserved patterns. A symbol named after any of them
//! is written with `_` added (`None_`, `NULL_`), or, where no suffix can free it (every
//! `str…` name is reserved in C), with `v` before it (`vstrain`).

/// Python 3's keywords and soft keywords (`match`, `case`, `type`, `_`), the builtins (3.8 to
/// 3.13, with those `site` adds: `exit`, `quit`, `help`, `copyright`, `credits`, `license`),
/// and the usual names of the modules the code or its user imports (`math`, `numpy`, `np`).
#[rustfmt::skip]
const PYTHON: &[&str] = &[
    // Keywords.
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
    // Soft keywords.
    "_", "case", "match", "type",
    // Builtins: functions, types, constants.
    "abs", "aiter", "all", "anext", "any", "ascii", "bin", "bool", "breakpoint", "bytearray",
    "bytes", "callable", "chr", "classmethod", "compile", "complex", "copyright", "credits",
    "delattr", "dict", "dir", "divmod", "enumerate", "eval", "exec", "exit", "filter", "float",
    "format", "frozenset", "getattr", "globals", "hasattr", "hash", "help", "hex", "id", "input",
    "int", "isinstance", "issubclass", "iter", "len", "license", "list", "locals", "map", "max",
    "memoryview", "min", "next", "object", "oct", "open", "ord", "pow", "print", "property", "quit",
    "range", "repr", "reversed", "round", "set", "setattr", "slice", "sorted", "staticmethod",
    "str", "sum", "super", "tuple", "vars", "zip", "Ellipsis", "NotImplemented",
    // Builtins: exceptions and warnings.
    "ArithmeticError", "AssertionError", "AttributeError", "BaseException", "BaseExceptionGroup",
    "BlockingIOError", "BrokenPipeError", "BufferError", "BytesWarning", "ChildProcessError",
    "ConnectionAbortedError", "ConnectionError", "ConnectionRefusedError", "ConnectionResetError",
    "DeprecationWarning", "EOFError", "EncodingWarning", "EnvironmentError", "Exception",
    "ExceptionGroup", "FileExistsError", "FileNotFoundError", "FloatingPointError", "FutureWarning",
    "GeneratorExit", "IOError", "ImportError", "ImportWarning", "IndentationError", "IndexError",
    "InterruptedError", "IsADirectoryError", "KeyError", "KeyboardInterrupt", "LookupError",
    "MemoryError", "ModuleNotFoundError", "NameError", "NotADirectoryError", "NotImplementedError",
    "OSError", "OverflowError", "PendingDeprecationWarning", "PermissionError",
    "ProcessLookupError", "PythonFinalizationError", "RecursionError", "ReferenceError",
    "ResourceWarning", "RuntimeError", "RuntimeWarning", "StopAsyncIteration", "StopIteration",
    "SyntaxError", "SyntaxWarning", "SystemError", "SystemExit", "TabError", "TimeoutError",
    "TypeError", "UnboundLocalError", "UnicodeDecodeError", "UnicodeEncodeError", "UnicodeError",
    "UnicodeTranslateError", "UnicodeWarning", "UserWarning", "ValueError", "Warning",
    "WindowsError", "ZeroDivisionError",
    // Modules.
    "math", "numpy", "np", "builtins", "cmath",
];

/// Whether Python reserves a name: [`PYTHON`], or a `__dunder__` name.
pub(crate) fn python(s: &str) -> bool {
    PYTHON.contains(&s) || (s.len() > 4 && s.starts_with("__") && s.ends_with("__"))
}

/// Rust's keywords (strict, reserved and weak, of every edition), the primitive types, the
/// crates every program sees, and the names of the standard prelude (`std::prelude::v1` and
/// those of the 2021 and 2024 editions): a binding named `None` or `Ok` is a pattern, not a
/// name. Macros (`vec`, `line`) live in a namespace of their own and are not reserved.
#[rustfmt::skip]
const RUST: &[&str] = &[
    // Keywords: strict, reserved, weak.
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub",
    "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type", "unsafe",
    "use", "where", "while", "abstract", "become", "box", "do", "final", "gen", "macro", "override",
    "priv", "try", "typeof", "unsized", "virtual", "yield", "union", "macro_rules", "raw", "safe",
    "_",
    // Primitive types.
    "bool", "char", "str", "i8", "i16", "i32", "i64", "i128", "isize", "u8", "u16", "u32", "u64",
    "u128", "usize", "f16", "f32", "f64", "f128",
    // Crates.
    "std", "core", "alloc",
    // The prelude.
    "Copy", "Send", "Sized", "Sync", "Unpin", "Drop", "Fn", "FnMut", "FnOnce", "AsyncFn",
    "AsyncFnMut", "AsyncFnOnce", "drop", "align_of", "align_of_val", "size_of", "size_of_val",
    "Box", "ToOwned", "Clone", "PartialEq", "PartialOrd", "Eq", "Ord", "AsRef", "AsMut", "Into",
    "From", "Default", "Iterator", "Extend", "IntoIterator", "DoubleEndedIterator",
    "ExactSizeIterator", "Option", "Some", "None", "Result", "Ok", "Err", "String", "ToString",
    "Vec", "TryFrom", "TryInto", "FromIterator", "Future", "IntoFuture", "Debug", "Hash",
];

/// Whether Rust reserves a name.
pub(crate) fn rust(s: &str) -> bool {
    RUST.contains(&s)
}

/// C's keywords, C89 to C23, and C++'s (a C file is often compiled as C++ or included by it),
/// with the alternative spellings of `<iso646.h>`.
#[rustfmt::skip]
const C_KEYWORDS: &[&str] = &[
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
    "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict",
    "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union",
    "unsigned", "void", "volatile", "while",
    // C23.
    "alignas", "alignof", "bool", "constexpr", "false", "nullptr", "static_assert", "thread_local",
    "true", "typeof", "typeof_unqual",
    // C++.
    "asm", "catch", "char8_t", "char16_t", "char32_t", "class", "concept", "consteval", "constinit",
    "const_cast", "co_await", "co_return", "co_yield", "decltype", "delete", "dynamic_cast",
    "explicit", "export", "friend", "mutable", "namespace", "new", "noexcept", "operator",
    "private", "protected", "public", "reinterpret_cast", "requires", "static_cast", "template",
    "this", "throw", "try", "typeid", "typename", "using", "virtual", "wchar_t",
    // <iso646.h>.
    "and", "and_eq", "bitand", "bitor", "compl", "not", "not_eq", "or", "or_eq", "xor", "xor_eq",
];

/// The names the C standard library declares or defines (C17 and C23, every header) that the
/// patterns of [`c`] do not cover, with the POSIX and GNU names `<math.h>`, `<stdio.h>`,
/// `<stdlib.h>`, `<time.h>` and `<endian.h>` add by default, and the system names GCC
/// predefines as macros outside strict ISO modes (`linux`, `unix`).
#[rustfmt::skip]
const C_LIBRARY: &[&str] = &[
    // Macros.
    "NULL", "EOF", "BUFSIZ", "I", "INFINITY", "NAN", "MAXFLOAT", "NZERO", "WEOF", "NFDBITS",
    "NGREG", "NSIG", "MINSIGSTKSZ", "L_ctermid", "L_cuserid", "L_tmpnam", "P_tmpdir", "WCONTINUED",
    "WEXITED", "WEXITSTATUS", "WIFCONTINUED", "WIFEXITED", "WIFSIGNALED", "WIFSTOPPED", "WNOHANG",
    "WNOWAIT", "WSTOPPED", "WSTOPSIG", "WTERMSIG", "WUNTRACED", "alloca", "assert", "assert_perror",
    "complex", "imaginary", "errno", "kill_dependency", "math_errhandling", "noreturn", "offsetof",
    "setjmp", "longjmp", "sigsetjmp", "sigmask", "stderr", "stdin", "stdout", "unreachable",
    "va_arg", "va_copy", "va_end", "va_start", "ckd_add", "ckd_sub", "ckd_mul", "be16toh",
    "be32toh", "be64toh", "le16toh", "le32toh", "le64toh", "htobe16", "htobe32", "htobe64",
    "htole16", "htole32", "htole64",
    // Types (besides the `…_t` ones).
    "FILE", "jmp_buf", "sigjmp_buf", "va_list", "once_flag", "memory_order", "lconv", "tm",
    "timespec", "imaxdiv", "div", "ldiv", "lldiv",
    // Objects.
    "environ", "signgam", "timezone", "daylight", "tzname",
    // Functions.
    "abort", "abs", "aligned_alloc", "asctime", "at_quick_exit", "atexit", "atof", "atoi", "atol",
    "atoll", "bsearch", "btowc", "c8rtomb", "c16rtomb", "c32rtomb", "call_once", "calloc",
    "clearerr", "clock", "ctime", "difftime", "exit", "fclose", "feclearexcept", "fegetenv",
    "fegetexceptflag", "fegetmode", "fegetround", "feholdexcept", "feof", "feraiseexcept", "ferror",
    "fesetenv", "fesetexcept", "fesetexceptflag", "fesetmode", "fesetround", "fetestexcept",
    "fetestexceptflag", "feupdateenv", "fflush", "fgetc", "fgetpos", "fgets", "fgetwc", "fgetws",
    "fopen", "fprintf", "fputc", "fputs", "fputwc", "fputws", "fread", "free", "free_sized",
    "free_aligned_sized", "freopen", "fscanf", "fseek", "fsetpos", "ftell", "fwide", "fwprintf",
    "fwrite", "fwscanf", "getc", "getchar", "getenv", "gets", "getwc", "getwchar", "gmtime",
    "gmtime_r", "imaxabs", "labs", "llabs", "localeconv", "localtime", "localtime_r", "malloc",
    "mblen", "mbrlen", "mbrtoc8", "mbrtoc16", "mbrtoc32", "mbrtowc", "mbsinit", "mbsrtowcs",
    "mbstowcs", "mbtowc", "mktime", "perror", "printf", "putc", "putchar", "puts", "putwc",
    "putwchar", "qsort", "quick_exit", "raise", "rand", "realloc", "remove", "rename", "rewind",
    "scanf", "setbuf", "setlocale", "setvbuf", "signal", "snprintf", "sprintf", "srand", "sscanf",
    "swprintf", "swscanf", "system", "time", "timegm", "timespec_get", "timespec_getres", "tmpfile",
    "tmpnam", "ungetc", "ungetwc", "vfprintf", "vfscanf", "vfwprintf", "vfwscanf", "vprintf",
    "vscanf", "vsnprintf", "vsprintf", "vsscanf", "vswprintf", "vswscanf", "vwprintf", "vwscanf",
    "wcrtomb", "wctob", "wctomb", "wctrans", "wctype", "wprintf", "wscanf", "main",
    // Predefined system macros.
    "linux", "unix", "i386", "sun", "sparc", "mips", "vax",
];

/// The functions and classification macros of `<math.h>` (C99 to C23, with the POSIX and GNU
/// ones: `j0`, `y1`, `gamma`, `drem` …) and of `<complex.h>`, without their suffixes: each is
/// reserved bare and with every type suffix of [`MATH_SUFFIXES`] (`sinf`, `sinl`, `sinf128`).
#[rustfmt::skip]
const MATH: &[&str] = &[
    "acos", "asin", "atan", "atan2", "cos", "sin", "tan", "acosh", "asinh", "atanh", "cosh", "sinh",
    "tanh", "exp", "exp2", "expm1", "frexp", "ilogb", "ldexp", "log", "log10", "log1p", "log2",
    "logb", "modf", "scalbn", "scalbln", "cbrt", "fabs", "hypot", "pow", "sqrt", "erf", "erfc",
    "lgamma", "tgamma", "ceil", "floor", "nearbyint", "rint", "lrint", "llrint", "round", "lround",
    "llround", "trunc", "fmod", "remainder", "remquo", "copysign", "nan", "nextafter", "nexttoward",
    "fdim", "fmax", "fmin", "fma",
    // C23.
    "acospi", "asinpi", "atanpi", "atan2pi", "cospi", "sinpi", "tanpi", "exp10", "exp10m1",
    "exp2m1", "log10p1", "log2p1", "logp1", "compoundn", "pown", "powr", "rootn", "rsqrt",
    "roundeven", "fromfp", "ufromfp", "fromfpx", "ufromfpx", "nextup", "nextdown", "fmaximum",
    "fminimum", "fmaximum_mag", "fminimum_mag", "fmaximum_num", "fminimum_num", "fmaximum_mag_num",
    "fminimum_mag_num", "fmaxmag", "fminmag", "canonicalize", "getpayload", "setpayload",
    "setpayloadsig", "totalorder", "totalordermag", "llogb", "quantize", "samequantum", "quantexp",
    "encodedec", "decodedec", "encodebin", "decodebin",
    // Classification and comparison macros.
    "fpclassify", "signbit", "iseqsig",
    // POSIX and GNU.
    "j0", "j1", "jn", "y0", "y1", "yn", "gamma", "lgamma_r", "gamma_r", "drem", "finite",
    "significand", "scalb", "sincos", "pow10", "matherr",
    // <complex.h>.
    "cabs", "carg", "cimag", "creal", "conj", "cproj", "cexp", "clog", "cpow", "csqrt", "csin",
    "ccos", "ctan", "casin", "cacos", "catan", "csinh", "ccosh", "ctanh", "casinh", "cacosh",
    "catanh", "clog10", "cerf", "cerfc", "cexp2", "cexpm1", "clog1p", "clog2", "clgamma", "ctgamma",
];

/// The type suffixes of the math functions: none, `float`, `long double`, the `_FloatN`,
/// `_FloatNx` and `_DecimalN` types.
#[rustfmt::skip]
const MATH_SUFFIXES: &[&str] = &[
    "", "f", "l", "f16", "f32", "f64", "f128", "f32x", "f64x", "f128x", "d32", "d64", "d128",
];

/// The narrowing operations of C23 (`fadd`, `daddl`, `f32mulf64`): a result type of
/// [`NARROWED`], an operation, and an argument type of [`MATH_SUFFIXES`].
const NARROWING: &[&str] = &["add", "sub", "mul", "div", "fma", "sqrt"];

/// The result types of the narrowing operations: `float`, `double`, the `_FloatN`, `_FloatNx`
/// and `_DecimalN` types.
#[rustfmt::skip]
const NARROWED: &[&str] = &[
    "f", "d", "f16", "f32", "f64", "f128", "f32x", "f64x", "f128x", "d32", "d64", "d128",
];

/// Prefixes C reserves when followed by a lower-case letter: `<ctype.h>` (`is`, `to`),
/// `<string.h>` (`str`, `mem`), `<wchar.h>` and `<wctype.h>` (`wcs`, `wmem`, `isw`, `tow`),
/// `<threads.h>` (`cnd_`, `mtx_`, `thrd_`, `tss_`), `<stdatomic.h>` (`atomic_`,
/// `memory_order_`), `<stdbit.h>` (`stdc_`), and POSIX's `<signal.h>` (`sa_`, `si_`, `sigev_`,
/// `sival_`).
#[rustfmt::skip]
const C_LOWER_PREFIXES: &[&str] = &[
    "is", "to", "str", "mem", "wcs", "wmem", "cnd_", "mtx_", "thrd_", "tss_", "atomic_",
    "memory_order_", "stdc_", "sa_", "si_", "sigev_", "sival_",
];

/// Prefixes C reserves when followed by an upper-case letter or a digit: `<errno.h>` (`E`),
/// `<signal.h>` (`SIG`), `<inttypes.h>` (`PRI`, `SCN`; also before a lower-case letter).
const C_UPPER_PREFIXES: &[&str] = &["E", "SIG", "PRI", "SCN"];

/// Whether C reserves a name: [`C_KEYWORDS`], [`C_LIBRARY`], a math function with any type
/// suffix, or a reserved pattern: `_` and an upper-case letter, `__` (the implementation's);
/// the prefixes of [`C_LOWER_PREFIXES`] and [`C_UPPER_PREFIXES`]; `…_t` (POSIX: types);
/// `M_…` (POSIX: `M_PI`); and a name of upper-case letters, digits and `_` with a `_` in it
/// (the standard's macros: `INT8_MAX`, `FLT_EPSILON`, `HUGE_VAL`, `LC_ALL`, `FE_UPWARD`,
/// `TIME_UTC`, `ATOMIC_VAR_INIT`, POSIX's `SEEK_SET`, `PATH_MAX`, `F_OK` …).
pub(crate) fn c(s: &str) -> bool {
    let after = |p: &str| s.strip_prefix(p).and_then(|r| r.chars().next());
    C_KEYWORDS.contains(&s)
        || C_LIBRARY.contains(&s)
        || math(s)
        || s.starts_with("__")
        || after("_").is_some_and(|c| c.is_ascii_uppercase())
        || C_LOWER_PREFIXES
            .iter()
            .any(|p| after(p).is_some_and(|c| c.is_ascii_lowercase()))
        || C_UPPER_PREFIXES.iter().any(|p| {
            after(p).is_some_and(|c| c.is_ascii_uppercase() || c.is_ascii_digit())
                || (*p == "PRI" || *p == "SCN") && after(p).is_some_and(|c| c.is_ascii_lowercase())
        })
        || s.ends_with("_t")
        || s.starts_with("M_")
        || (s.contains('_')
            && s.chars()
                .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_'))
}

/// Macros of `<math.h>` and `<complex.h>` that take a type suffix in upper case (`SNANF32`,
/// `CMPLXL`).
const MATH_MACROS: &[&str] = &["SNAN", "CMPLX"];

/// Whether a name is a math function of [`MATH`] with a type suffix, a macro of
/// [`MATH_MACROS`] with one, or a C23 narrowing operation.
fn math(s: &str) -> bool {
    if MATH_MACROS.iter().any(|m| {
        s.strip_prefix(m).is_some_and(|rest| {
            rest == rest.to_ascii_uppercase()
                && MATH_SUFFIXES.contains(&rest.to_ascii_lowercase().as_str())
        })
    }) {
        return true;
    }
    let suffixed = |base: &str| {
        s.strip_prefix(base)
            .is_some_and(|rest| MATH_SUFFIXES.contains(&rest))
    };
    if MATH.iter().any(|b| suffixed(b)) {
        return true;
    }
    // fadd, daddl, f32mulf64, dsqrtd128: a result type, the operation, an argument type.
    NARROWED.iter().any(|result| {
        s.strip_prefix(result).is_some_and(|rest| {
            NARROWING.iter().any(|op| {
                rest.strip_prefix(op)
                    .is_some_and(|arg| MATH_SUFFIXES.contains(&arg))
            })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_patterns_and_lists() {
        // (name, reserved in C, in Python, in Rust)
        let cases: &[(&str, bool, bool, bool)] = &[
            ("NULL", true, false, false),
            ("errno", true, false, false),
            ("EOF", true, false, false),
            ("I", true, false, false),
            ("complex", true, true, false),
            ("imaginary", true, false, false),
            ("bool", true, true, true),
            ("math_errhandling", true, false, false),
            ("HUGE_VAL", true, false, false),
            ("INT8_MAX", true, false, false),
            ("EDOM", true, false, false),
            ("E2BIG", true, false, false),
            ("isalpha", true, false, false),
            ("toupper", true, false, false),
            ("strain", true, false, false),
            ("memo", true, false, false),
            ("sinf", true, false, false),
            ("cosl", true, false, false),
            ("sinf128", true, false, false),
            ("SNANF32X", true, false, false),
            ("CMPLXL", true, false, false),
            ("y0", true, false, false),
            ("j1", true, false, false),
            ("gamma", true, false, false),
            ("daddl", true, false, false),
            ("f32mulf64", true, false, false),
            ("size_t", true, false, false),
            ("M_PI", true, false, false),
            ("linux", true, false, false),
            ("Ok", false, false, true),
            ("None", false, true, true),
            ("Vec", false, false, true),
            ("u8", false, false, true),
            ("print", false, true, false),
            ("np", false, true, false),
            ("__x__", true, true, false),
            // Free everywhere: the names of ordinary symbols.
            ("theta1", false, false, false),
            ("L1", false, false, false),
            ("E", false, false, false),
            ("Ex", false, false, false),
            ("is", false, true, false),
            ("to", false, false, false),
            ("is_x", false, false, false),
            ("str_", false, false, false),
            ("sine", false, false, false),
            ("d3", false, false, false),
            ("a2", false, false, false),
            ("Lx", false, false, false),
            ("L_a", false, false, false),
        ];
        for &(name, in_c, in_python, in_rust) in cases {
            assert_eq!(c(name), in_c, "C: {name}");
            assert_eq!(python(name), in_python, "Python: {name}");
            assert_eq!(rust(name), in_rust, "Rust: {name}");
        }
    }
}
