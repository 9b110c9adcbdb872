// uPlot, shipped minified: index.html loads node_modules/uplot/dist/uPlot.iife.min.js
// (a classic script that defines the global uPlot) before the page's modules.
export default globalThis.uPlot;
