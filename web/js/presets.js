// The preset graphs (springs-scenes' presets) that w15.2 and w15.3 both
// offer, with their names in the menus: value, name.

export const PRESETS = [
  ['loop', 'Loop graph'],
  ['hub', 'One landmark, seen by all'],
  ['apartment', 'The Apartment'],
  ['chain', 'Chain'],
];
