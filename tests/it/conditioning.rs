//! The numeric check follows the conditioning of what it evaluates: true results with high
//! multiples (cos 11θ, sin 17θ, whose expanded forms have terms 10⁵ times their value) pass in
//! every kind that evaluates them, and values beyond floating point are refused (exit 2, "out
//! of range for the numeric check", located), never reported as a failed verification. That a
//! wrong entry still fails is tested beside the checks (`verify::tally`, `verify::forward`).

use crate::common::{run, temp_problem};

/// (name, file name, text, exit code, what the message says and where it points)
type Case = (
    &'static str,
    &'static str,
    String,
    i32,
    &'static [&'static str],
);

fn toml(kind: &str, body: &str) -> String {
    format!("title = \"t\"\nkind = \"{kind}\"\n{body}")
}

fn cases() -> Vec<Case> {
    vec![
        (
            "matrix product of cos 11θ and sin 17θ",
            "product.toml",
            toml(
                "matrix-product",
                "[[matrices]]\nrows = [[\"cos(11*t)\", \"sin(17*t)\"], [\"-sin(17*t)\", \"cos(11*t)\"]]\n\
                 [[matrices]]\nrows = [[\"cos(11*t)\", \"sin(17*t)\"], [\"sin(17*t)\", \"cos(11*t)\"]]\n",
            ),
            0,
            &["verified"],
        ),
        (
            "frame turned by 17θ, a symbolic point",
            "frame.toml",
            toml(
                "frames-3d",
                "[frame]\naxes = \"moving\"\n[[frame.motions]]\nrotate = \"z\"\nangle = \"17*theta\"\n\
                 [[frame.motions]]\ntranslate = [\"a\", \"b\", \"c\"]\n\
                 [[points]]\nname = \"P\"\ngiven-in = 2\ncoords = [\"x\", \"y\", \"z\"]\n",
            ),
            0,
            &["verified"],
        ),
        (
            "rotations by 17θ₁ and 11θ₂",
            "rotations.toml",
            toml(
                "rotation-sequence",
                "axes = \"fixed\"\n[[rotations]]\naxis = \"x\"\nangle = \"17*theta1\"\n\
                 [[rotations]]\naxis = \"z\"\nangle = \"11*theta2\"\n",
            ),
            0,
            &["verified"],
        ),
        (
            "2D turns by 17θ and back by 11θ",
            "turns.toml",
            toml(
                "transform-2d",
                "[shape]\npoints = [[\"x1\", \"y1\"], [\"2\", \"5\"]]\nlabels = [\"P\", \"Q\"]\n\
                 [[operations]]\nop = \"rotate\"\nangle = \"17*theta\"\ndirection = \"anticlockwise\"\n\
                 [[operations]]\nop = \"rotate\"\nangle = \"11*theta\"\ndirection = \"clockwise\"\n",
            ),
            0,
            &["verified"],
        ),
        (
            "a chain twisted by 11γ and 17β",
            "chain.toml",
            toml(
                "dh-forward",
                "[robot]\n[[robot.links]]\njoint = \"revolute\"\na = \"L1\"\nalpha = \"11*gamma\"\nd = \"0\"\ntheta = \"theta1\"\n\
                 [[robot.links]]\njoint = \"revolute\"\na = \"L2\"\nalpha = \"17*beta\"\nd = \"0\"\ntheta = \"theta2\"\n",
            ),
            0,
            &["verified"],
        ),
        (
            "a lesson's claims with cos 11θ and sin 17θ",
            "multiples.md",
            "# Multiples\n\n```kinematex\nRz(11*t) * Rz(6*t) = Rz(17*t)\n\
             sin(17*t) = 2*sin(8*t)*cos(9*t) + sin(t)\ncos(11*t)^2 + sin(11*t)^2 = 1\n```\n"
                .into(),
            0,
            &["verified"],
        ),
        (
            "a lesson's power beyond floating point",
            "huge.md",
            "# Huge\n\n```kinematex\nwith a = 1e40\na^32\n```\n".into(),
            2,
            &["out of range for the numeric check", "huge.md:5:1"],
        ),
        (
            "a product's entry beyond floating point",
            "huge.toml",
            toml(
                "matrix-product",
                "[[matrices]]\nrows = [[\"(1e40)^8\"]]\n[[matrices]]\nrows = [[\"x\"]]\n",
            ),
            2,
            &["out of range for the numeric check", "huge.toml"],
        ),
    ]
}

#[test]
fn high_multiples_pass_and_values_beyond_floating_point_are_refused() {
    let mut failures = Vec::new();
    for (name, file, text, code, says) in cases() {
        let (_dir, path) = temp_problem(file, text.as_bytes());
        let out = run(&["check", path.to_str().unwrap()]);
        let all = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        if out.status.code() != Some(code) || !says.iter().all(|s| all.contains(s)) {
            failures.push(format!(
                "{name}: exit {:?}, want {code}\n{all}",
                out.status.code()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n---\n"));
}
