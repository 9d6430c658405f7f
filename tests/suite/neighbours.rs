//! The k-d tree against brute force, with h over three decades and
//! periodic wrap.
use dustsph::domain::Domain;
use dustsph::neighbours::{brute, KdTree};
use dustsph::particles::Vec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A cluster straddling the periodic corner: spacing, and so h, spans three decades.
fn particles(n: usize, seed: u64) -> (Vec<Vec3>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut pos = Vec::new();
    let mut h = Vec::new();
    for _ in 0..n {
        let s = 10f64.powf(-3.0 * rng.random::<f64>());
        let c = Vec3::new(0.02, 0.98, 0.5);
        let d = Vec3::new(
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
        );
        let x = c + d * s;
        pos.push(x.map(|v| v.rem_euclid(1.0)));
        h.push(0.2 * s);
    }
    (pos, h)
}

fn check(domain: Domain, seed: u64) {
    let (pos, h) = particles(2500, seed);
    let hmin = h.iter().cloned().fold(f64::INFINITY, f64::min);
    let hmax = h.iter().cloned().fold(0.0, f64::max);
    assert!(
        hmax / hmin > 900.0,
        "h must span three decades, got {}",
        hmax / hmin
    );
    let tree = KdTree::build(&pos, &h, domain);
    let mut total = 0usize;
    for i in 0..pos.len() {
        let g = tree.gather(pos[i], 2.0 * h[i]);
        assert_eq!(
            g,
            brute::gather(&pos, &domain, pos[i], 2.0 * h[i]),
            "gather of {i}"
        );
        let s = tree.symmetric(pos[i], h[i], 2.0);
        assert_eq!(
            s,
            brute::symmetric(&pos, &h, &domain, i, 2.0),
            "symmetric of {i}"
        );
        total += s.len();
    }
    assert!(
        total > 10 * pos.len(),
        "test must exercise real neighbour sets"
    );
}

#[test]
fn kdtree_matches_brute_force_in_open_domain() {
    check(Domain::open(), 1);
}

#[test]
fn kdtree_matches_brute_force_with_periodic_wrap() {
    check(Domain::periodic_box([0.0; 3], [1.0; 3]), 2);
}

#[test]
fn kdtree_matches_brute_force_after_h_update() {
    let (pos, mut h) = particles(1500, 3);
    let d = Domain::periodic_box([0.0; 3], [1.0; 3]);
    let mut tree = KdTree::build(&pos, &h, d);
    for (k, v) in h.iter_mut().enumerate() {
        *v *= if k % 3 == 0 { 1.7 } else { 0.6 };
    }
    tree.update_h(&h);
    for i in 0..pos.len() {
        assert_eq!(
            tree.symmetric(pos[i], h[i], 2.0),
            brute::symmetric(&pos, &h, &d, i, 2.0)
        );
    }
}

#[test]
fn leaf_candidate_lists_contain_every_brute_force_neighbour() {
    for domain in [Domain::open(), Domain::periodic_box([0.0; 3], [1.0; 3])] {
        let (pos, h) = particles(2000, 4);
        let tree = KdTree::build(&pos, &h, domain);
        let order = tree.order().to_vec();
        let mut cand = Vec::new();
        for (node, start, end) in tree.leaves() {
            let radius = 2.0 * tree.node_hmax(node);
            tree.leaf_candidates_within(node, radius, &mut cand);
            for &i in &order[start..end] {
                let i = i as usize;
                for j in brute::gather(&pos, &domain, pos[i], 2.0 * h[i]) {
                    assert!(cand.contains(&j), "gather: leaf {node} misses {j} for {i}");
                }
            }
            tree.leaf_candidates_symmetric(node, 2.0, &mut cand);
            for &i in &order[start..end] {
                for j in brute::symmetric(&pos, &h, &domain, i as usize, 2.0) {
                    assert!(
                        cand.contains(&j),
                        "symmetric: leaf {node} misses {j} for {i}"
                    );
                }
            }
        }
    }
}
