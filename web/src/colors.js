// Colours shared by the 3D views and the legends.
export const markerColors = { thorax: '#d62728', right_wing: '#1f77b4', left_wing: '#2ca02c', other: '#7f7f7f' };

// One colour per papilio::FillMethod (core/marker.hpp), indexed by its numeric code.
export const fillColors = [
  '#444444', // measured
  '#ff00ff', // missing
  '#ff7f0e', // spline
  '#9467bd', // symmetry
  '#8c564b', // extrapolated
  '#17becf', // dorsal_ventral
  '#bcbd22', // dorsal_only
  '#e377c2', // ventral_only
  '#ffbf00', // xgboost
  '#00c853', // model
  '#6d4c41', // solved
];

export function markerColor(role) {
  return markerColors[role] || markerColors.other;
}
