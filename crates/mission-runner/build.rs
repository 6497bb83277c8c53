//! Compiles `src/logger_shim.c`, the runner's `fmi2CallbackLogger`: the logger is a C
//! variadic function (`void logger(env, instance, status, category, message, ...)`), which
//! stable Rust can call but cannot define. The shim formats the message with `vsnprintf`
//! and hands the formatted text to the Rust side (see `fmu.rs`, "The logger").

fn main() {
    println!("cargo:rerun-if-changed=src/logger_shim.c");
    cc::Build::new()
        .file("src/logger_shim.c")
        .warnings(true)
        .extra_warnings(true)
        .warnings_into_errors(true)
        .compile("mission_runner_logger_shim");
}
