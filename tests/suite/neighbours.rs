//! The k-d tree against brute force, with h over three decades and
//! periodic wrap.
use dustsph::domain::Domain;
use dustsph::neighbours::{brute, lists, KdTree, NeighbourLists};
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

/// The brute-force symmetric set of i without i itself (the lists leave
/// the particle out).
fn others(pos: &[Vec3], h: &[f64], domain: &Domain, i: usize) -> Vec<u32> {
    let mut v = brute::symmetric(pos, h, domain, i, 2.0);
    v.retain(|&j| j as usize != i);
    v
}

/// Sorted copy of particle i's list.
fn sorted(lists: &NeighbourLists, i: usize) -> Vec<u32> {
    let mut v = lists.of(i).to_vec();
    v.sort_unstable();
    v
}

/// The leaf-walk symmetric lists (every particle, or only the marked ones)
/// are the brute-force symmetric sets, in a tree whose particles are not in
/// index order.
#[test]
fn symmetric_lists_match_brute_force_for_all_and_for_a_subset() {
    for (domain, seed) in [
        (Domain::open(), 5),
        (Domain::periodic_box([0.0; 3], [1.0; 3]), 6),
    ] {
        let (pos, h) = particles(1500, seed);
        let tree = KdTree::build(&pos, &h, domain);
        let only: Vec<bool> = (0..pos.len()).map(|i| i % 7 == 2).collect();
        let all = NeighbourLists::symmetric_of(&tree, &pos, &h, 2.0, None);
        let some = NeighbourLists::symmetric_of(&tree, &pos, &h, 2.0, Some(&only));
        for (i, &marked) in only.iter().enumerate() {
            let want = others(&pos, &h, &domain, i);
            assert_eq!(sorted(&all, i), want, "all: particle {i}");
            let want_some = if marked { want } else { Vec::new() };
            assert_eq!(sorted(&some, i), want_some, "subset: particle {i}");
        }
    }
}

/// Lists built with the margin at the old h, after a few particles' h grew
/// past the margin and the rest by less: the patched compaction gives the
/// exact symmetric sets at the new h for every listed particle (the grown
/// ones walk, the others gain the grown ones that now reach them).
#[test]
fn patched_lists_are_the_exact_symmetric_sets_after_a_few_h_outgrew_them() {
    for (domain, seed) in [
        (Domain::open(), 7),
        (Domain::periodic_box([0.0; 3], [1.0; 3]), 8),
    ] {
        let (pos, h_old) = particles(1500, seed);
        let tree_old = KdTree::build(&pos, &h_old, domain);
        let margin_lists =
            NeighbourLists::symmetric_of(&tree_old, &pos, &h_old, lists::MARGIN * 2.0, None);
        let grown: Vec<usize> = (0..pos.len()).filter(|i| i % 97 == 5).collect();
        let h: Vec<f64> = (0..pos.len())
            .map(|i| {
                let f = if grown.contains(&i) {
                    1.6
                } else {
                    0.9 + 0.2 * ((i % 11) as f64 / 10.0)
                };
                h_old[i] * f
            })
            .collect();
        let mut tree = tree_old.clone();
        tree.update_h(&h);
        let active: Vec<bool> = (0..pos.len())
            .map(|i| i % 3 != 0 || grown.contains(&i))
            .collect();
        let patched =
            margin_lists.compact_patched(&tree, &pos, &h, 2.0, &domain, Some(&active), &grown);
        let mut gained = 0;
        for (i, &listed) in active.iter().enumerate() {
            let want = if listed {
                others(&pos, &h, &domain, i)
            } else {
                Vec::new()
            };
            assert_eq!(sorted(&patched, i), want, "particle {i}");
            gained += want
                .iter()
                .filter(|&&j| !margin_lists.of(i).contains(&j))
                .count();
        }
        assert!(
            gained > 0,
            "the test must grow some h past the margin's reach"
        );
    }
}

/// A tree with particles removed (accretion inside a block cycle: no
/// rebuild) and refitted to the rest answers as the brute force over the
/// rest, in a tree whose order is not the index order and with leaves
/// emptied outright.
#[test]
fn tree_after_removing_particles_matches_brute_force_over_the_rest() {
    for domain in [Domain::open(), Domain::periodic_box([0.0; 3], [1.0; 3])] {
        let (pos, h) = particles(1500, 9);
        let mut tree = KdTree::build(&pos, &h, domain);
        // every 7th particle, and a whole leaf
        let (_, s0, e0) = tree.leaves()[3];
        let leaf: Vec<u32> = tree.order()[s0..e0].to_vec();
        let keep: Vec<bool> = (0..pos.len())
            .map(|i| i % 7 != 3 && !leaf.contains(&(i as u32)))
            .collect();
        tree.remove(&keep);
        let rest = |v: &[f64]| -> Vec<f64> {
            v.iter().zip(&keep).filter(|p| *p.1).map(|p| *p.0).collect()
        };
        let pos2: Vec<Vec3> = pos
            .iter()
            .zip(&keep)
            .filter(|p| *p.1)
            .map(|p| *p.0)
            .collect();
        let h2 = rest(&h);
        tree.refit(&pos2, &h2);
        assert_eq!(tree.len(), pos2.len());
        assert!(
            tree.leaves().iter().any(|&(_, s, e)| s == e),
            "a leaf must be empty"
        );
        for i in 0..pos2.len() {
            assert_eq!(
                tree.symmetric(pos2[i], h2[i], 2.0),
                brute::symmetric(&pos2, &h2, &domain, i, 2.0),
                "particle {i}"
            );
        }
        let lists = NeighbourLists::symmetric_of(&tree, &pos2, &h2, 2.0, None);
        for i in 0..pos2.len() {
            assert_eq!(
                sorted(&lists, i),
                others(&pos2, &h2, &domain, i),
                "leaf walk, particle {i}"
            );
        }
    }
}
