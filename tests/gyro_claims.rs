//! The gyro claims (issue 18): derivations/11-gyro.md's claim blocks all
//! hold, and the checker rejects a false gyro claim (a sign, a scheme's
//! residual, a scheme or mount that does not exist), naming it.

use rotmod::paper::check::check_text;

#[test]
fn the_gyro_derivation_holds() {
    let text = include_str!("../derivations/11-gyro.md");
    let results = check_text(text, "11-gyro.md").unwrap();
    assert!(results.len() >= 25, "{} claims", results.len());
    let failed: Vec<String> = (results.iter())
        .filter(|r| r.failure.is_some())
        .map(|r| r.to_string())
        .collect();
    assert!(failed.is_empty(), "{failed:#?}");
}

#[test]
fn a_false_gyro_claim_fails() {
    let text = "```claim\n\
        gyro(block, reversing).dV[x].G1y = 20*pi*a_z\n\
        gyro(block).psi[y] = (G0y + G1y*w)*T\n\
        gyro(block, four-stage-180).dS[x].G1y = 0\n\
        gyro(block, nosuch).psi[y] = 0\n\
        gyro(sideways).psi[y] = 0\n\
        gyro(platform).psi[y] = G0y*T\n\
        ```\n";
    let reports: Vec<(bool, String)> = (check_text(text, "t.md").unwrap().iter())
        .map(|r| (r.failure.is_some(), r.to_string()))
        .collect();
    let expected = [
        (true, "derived - claimed = -40*a_z*pi"),
        (true, "derived - claimed = -2*G1y*T*w"),
        (true, "derived - claimed = -16200*a_z*pi"),
        (true, "no shipped scheme of this name"),
        (true, "unknown target `gyro(sideways).psi[y]`"),
        (false, ""),
    ];
    assert_eq!(reports.len(), expected.len(), "{reports:#?}");
    for ((failed, report), (should_fail, text)) in reports.iter().zip(expected) {
        assert_eq!(*failed, should_fail, "{report}");
        assert!(report.contains(text), "{report} lacks {text}");
    }
}
