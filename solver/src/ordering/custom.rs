//! A caller-supplied order, checked to be a permutation of `0..n`.

use super::OrderingError;

/// Checks that `perm` lists every id in `0..n` exactly once. Reports the
/// first problem found, scanning left to right (length first).
pub fn validate_permutation(perm: &[usize], n: usize) -> Result<(), OrderingError> {
    if perm.len() != n {
        return Err(OrderingError::WrongLength {
            expected: n,
            got: perm.len(),
        });
    }
    let mut seen_at = vec![usize::MAX; n];
    for (position, &variable) in perm.iter().enumerate() {
        if variable >= n {
            return Err(OrderingError::OutOfRange {
                position,
                variable,
                num_variables: n,
            });
        }
        if seen_at[variable] != usize::MAX {
            return Err(OrderingError::Duplicate {
                variable,
                first: seen_at[variable],
                second: position,
            });
        }
        seen_at[variable] = position;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_permutations_and_the_empty_order() {
        assert_eq!(validate_permutation(&[2, 0, 1], 3), Ok(()));
        assert_eq!(validate_permutation(&[], 0), Ok(()));
    }

    #[test]
    fn reports_the_first_problem_with_its_data() {
        assert_eq!(
            validate_permutation(&[0, 1], 3),
            Err(OrderingError::WrongLength {
                expected: 3,
                got: 2
            })
        );
        assert_eq!(
            validate_permutation(&[0, 7, 1], 3),
            Err(OrderingError::OutOfRange {
                position: 1,
                variable: 7,
                num_variables: 3
            })
        );
        assert_eq!(
            validate_permutation(&[1, 0, 1], 3),
            Err(OrderingError::Duplicate {
                variable: 1,
                first: 0,
                second: 2
            })
        );
    }
}
