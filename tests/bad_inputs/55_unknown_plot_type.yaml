outputs:
  plots: [{type: pie_chart}]
