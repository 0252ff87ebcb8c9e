//! The model a calibration fits: a pure function from a parameter vector to an output
//! vector, evaluated in batches so that an implementation may run a batch in parallel.
//! Results must not depend on the order or the threads a batch runs on: the fit is then
//! the same whatever the thread count (docs/calibrate.md, "Determinism").

use rayon::prelude::*;

/// A model evaluated at several points at once; result `i` belongs to point `i`.
pub trait Model: Sync {
    fn eval_batch(&self, points: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>>;
}

/// A closure run on rayon's pool, one point per task.
pub struct ParallelFn<F>(pub F);

impl<F> Model for ParallelFn<F>
where
    F: Fn(&[f64]) -> Result<Vec<f64>, String> + Sync + Send,
{
    fn eval_batch(&self, points: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>> {
        // `collect` on an indexed parallel iterator keeps the order of the points
        points.par_iter().map(|p| (self.0)(p)).collect()
    }
}

/// Where evaluations are kept between runs (a folder of files in the program; memory in
/// tests). Keys come from [`point_key`].
pub trait EvalStore: Sync {
    fn get(&self, key: &str) -> Option<Vec<f64>>;
    /// Keep an evaluation; a failure to keep it is the store's message.
    fn put(&self, key: &str, outputs: &[f64]) -> Result<(), String>;
}

/// The exact bits of a parameter vector as a key: a resumed fit takes the same steps and
/// asks for bit-identical points, so only exact matches are reused.
pub fn point_key(point: &[f64]) -> String {
    point.iter().map(|x| format!("{:016x}", x.to_bits())).collect::<Vec<_>>().join("-")
}

/// A model whose evaluations are looked up in a store first and kept there after.
pub struct Cached<'a, M: Model, S: EvalStore> {
    pub model: &'a M,
    pub store: &'a S,
}

impl<M: Model, S: EvalStore> Model for Cached<'_, M, S> {
    fn eval_batch(&self, points: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>> {
        let keys: Vec<String> = points.iter().map(|p| point_key(p)).collect();
        let mut out: Vec<Option<Result<Vec<f64>, String>>> = keys.iter().map(|k| self.store.get(k).map(Ok)).collect();
        let missing: Vec<usize> = (0..points.len()).filter(|&i| out[i].is_none()).collect();
        if !missing.is_empty() {
            let todo: Vec<Vec<f64>> = missing.iter().map(|&i| points[i].clone()).collect();
            for (&i, r) in missing.iter().zip(self.model.eval_batch(&todo)) {
                let r = match r {
                    Ok(v) => self.store.put(&keys[i], &v).map(|()| v),
                    Err(e) => Err(e),
                };
                out[i] = Some(r);
            }
        }
        out.into_iter().map(|r| r.unwrap_or_else(|| Err("no result".into()))).collect()
    }
}

/// A store in memory (tests, and callers that keep nothing).
#[derive(Default)]
pub struct MemoryStore {
    pub map: std::sync::Mutex<std::collections::BTreeMap<String, Vec<f64>>>,
}

impl EvalStore for MemoryStore {
    fn get(&self, key: &str) -> Option<Vec<f64>> {
        self.map.lock().ok()?.get(key).cloned()
    }
    fn put(&self, key: &str, outputs: &[f64]) -> Result<(), String> {
        self.map.lock().map_err(|e| e.to_string())?.insert(key.to_string(), outputs.to_vec());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn cached_points_are_not_evaluated_again() {
        let calls = AtomicUsize::new(0);
        let m = ParallelFn(|p: &[f64]| {
            calls.fetch_add(1, Ordering::SeqCst);
            Ok(vec![p[0] * 2.0])
        });
        let store = MemoryStore::default();
        let c = Cached { model: &m, store: &store };
        let pts = vec![vec![1.0], vec![2.0]];
        let a = c.eval_batch(&pts);
        let b = c.eval_batch(&[vec![2.0], vec![3.0]]);
        assert_eq!(a[1], Ok(vec![4.0]));
        assert_eq!(b[0], Ok(vec![4.0]));
        assert_eq!(b[1], Ok(vec![6.0]));
        assert_eq!(calls.load(Ordering::SeqCst), 3);
        assert_ne!(point_key(&[0.1 + 0.2]), point_key(&[0.3]));
    }
}
