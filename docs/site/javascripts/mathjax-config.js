// MathJax 2.7 for pymdownx.arithmatex's generic output: \( \) and \[ \] inside
// class="arithmatex" elements only. Loaded before MathJax.js, from the site itself.
window.MathJax = {
  tex2jax: {
    inlineMath: [["\\(", "\\)"]],
    displayMath: [["\\[", "\\]"]],
    processEscapes: true,
    processEnvironments: true,
    ignoreClass: ".*",
    processClass: "arithmatex",
  },
  "HTML-CSS": { availableFonts: ["TeX"], imageFont: null },
  CommonHTML: { webFont: "TeX" },
  menuSettings: { zoom: "None" },
  showMathMenu: false,
};
